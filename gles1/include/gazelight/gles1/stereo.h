/* Both eyes of an HMD from one GL ES program: for an HMD profile (a built-in name such as "v8" or a
 * profile file, docs/hmd-setup.md), the size of the frame the display takes and, per eye, the GL
 * viewport, the projection of the eye's field of view and the eye's offset from the head (half the
 * interpupillary distance to each side, parallel view axes). A program draws each eye with
 *
 *   glViewport(eye.viewport[0], eye.viewport[1], eye.viewport[2], eye.viewport[3]);
 *   glMatrixMode(GL_PROJECTION); glLoadMatrixf(eye.projection);
 *   glMatrixMode(GL_MODELVIEW);  glLoadMatrixf(eye.head_to_eye);  ... then the head's view, the scene.
 *
 * Side-by-side profiles put the left eye in the left half; frame-sequential ones give both eyes the
 * whole frame (draw one per eglSwapBuffers, left first). */
#ifndef GAZELIGHT_GLES1_STEREO_H
#define GAZELIGHT_GLES1_STEREO_H

#ifdef __cplusplus
extern "C" {
#endif

struct gazelight_stereo_eye { /* NOLINT(readability-identifier-naming): a C API's name */
  /** x, y, width, height in GL window coordinates (origin bottom left). */
  int viewport[4];
  /** Column-major, as glLoadMatrixf takes it. */
  float projection[16];
  /** Head space → eye space: a translation by ∓IPD/2 along x (left eye: +IPD/2). */
  float head_to_eye[16];
};

struct gazelight_stereo { /* NOLINT(readability-identifier-naming): a C API's name */
  /** The frame eglCreateWindowSurface should be given. */
  int frame_width;
  int frame_height;
  /** 1 when the eyes alternate frames (frame-sequential), 0 when both are in every frame. */
  int frame_sequential;
  struct gazelight_stereo_eye eyes[2]; /* left, right */
};

/** Fills `stereo` for profile `hmd` with the depth range [near_plane, far_plane] (0 < near < far).
 * Returns 0, or -1 after printing why on stderr ("gazelight stereo: unknown HMD profile ..."). */
int gazelight_stereo_for_hmd(const char* hmd, float near_plane, float far_plane,
                             struct gazelight_stereo* stereo);

#ifdef __cplusplus
}
#endif

#endif
