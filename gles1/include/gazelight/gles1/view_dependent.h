/* gazelight's view-dependent light controllers for GL ES programs: the intensity a light should
 * have for the eye looking now, to scale its GL_AMBIENT, GL_DIFFUSE and GL_SPECULAR by before
 * glLightfv (as gazelight's own frame loop does; docs/view-dependent-lighting.md). All positions
 * and directions are in world space; `view` is the eye's world → eye matrix (column-major, as
 * glLoadMatrixf takes it), whose camera looks down its −z axis.
 *
 *   float k = gazelight_gaze_light_intensity(view, GAZELIGHT_GAZE_SPOT, lamp, beam, 1.0f);
 *   GLfloat diffuse[4] = {k * 0.8f, k * 0.8f, k * 0.7f, 1.0f};
 *   glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse); */
#ifndef GAZELIGHT_GLES1_VIEW_DEPENDENT_H
#define GAZELIGHT_GLES1_VIEW_DEPENDENT_H

#ifdef __cplusplus
extern "C" {
#endif

enum { GAZELIGHT_GAZE_DIRECTIONAL = 0, GAZELIGHT_GAZE_POINT = 1, GAZELIGHT_GAZE_SPOT = 2 };

/** Lights magnified in the gaze: 1 + gain · factor, the factor 1 inside the 15-degree foveal disc
 * round the view axis and falling off as 1/distance from it outside. `kind` is one of
 * GAZELIGHT_GAZE_*; `position` is unused for directional lights, `direction` (where the light
 * shines) for point lights. */
float gazelight_gaze_light_intensity(const float view[16], int kind, const float position[3],
                                     const float direction[3], float gain);

/** The beam lamp (the helicopter's projector) with the paper's parameters: c0 + c1·D + c2·A from the
 * eye's distance to the beam's axis (D) and how straight the beam points at the eye (A). */
float gazelight_beam_lamp_intensity(const float view[16], const float position[3], const float direction[3]);

#ifdef __cplusplus
}
#endif

#endif
