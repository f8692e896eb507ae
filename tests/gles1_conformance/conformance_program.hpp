// What every GLES 1.1 conformance program shares: the EGL pbuffer setup, the error lines, the image
// file and a tessellated sphere. The programs use the plain C API of <EGL/egl.h> and <GLES/gl.h>
// only, so the same source links against Mesa (the reference) and against gazelight's libraries.
//
// A program is run as `<program> OUTPUT.pam`:
//   - stdout: one line per glGetError() it checks, `error after <what>: 0x0500` (four hex digits,
//     0x0000 for GL_NO_ERROR), lines `extension <name>: yes|no` for the extensions whose presence
//     changes what the spec says a check must return, a few `<fact>: yes|no` lines for state a
//     check must leave unchanged, and state_queries' `get <what>: <values>` lines (the test reads
//     them all, conformance_test.cpp);
//   - stderr: `renderer: <GL_VERSION> | <GL_RENDERER>`, and a message when EGL setup fails;
//   - exit code 0, 1 when EGL setup or writing the image fails, 2 without exactly one argument;
//   - with GLES1_CONFORMANCE_WITHOUT_REFUSED=1 in the environment, the calls a program makes
//     through refused() are left out (their error lines are still printed): Mesa run so draws what
//     gazelight must draw, since gazelight refuses those calls and a refused call changes nothing;
//   - OUTPUT.pam: the colour buffer read with glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE), written as a
//     netpbm PAM file: the header "P7\nWIDTH w\nHEIGHT h\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\n
//     ENDHDR\n", then w × h × 4 bytes, R G B A per pixel, rows top to bottom (the reverse of GL's
//     bottom-up rows), so that image viewers show what a window would.
#pragma once

#include <EGL/egl.h>
#include <GLES/gl.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <vector>

namespace conformance {

inline constexpr int kWidth = 128;
inline constexpr int kHeight = 96;

/// An EGL display, pbuffer surface and GLES 1.1 context, current after setup().
struct Context {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLSurface surface = EGL_NO_SURFACE;
  EGLContext context = EGL_NO_CONTEXT;
  int width = kWidth;
  int height = kHeight;

  ~Context() {
    if (display != EGL_NO_DISPLAY) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
      if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
      eglTerminate(display);
    }
  }
};

inline bool fail(const char* what) {
  std::fprintf(stderr, "EGL setup failed: %s (eglGetError 0x%04X)\n", what,
               static_cast<unsigned>(eglGetError()));
  return false;
}

/// The EGL steps every program takes, in order: the default display, an RGBA8 config with a depth
/// buffer of 16 bits or more that supports pbuffers and ES 1.x, a w × h pbuffer, an ES 1 context.
/// On failure prints the step and EGL's error to stderr and returns false.
inline bool setup(Context& c, int width = kWidth, int height = kHeight) {
  c.width = width;
  c.height = height;
  c.display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (c.display == EGL_NO_DISPLAY) return fail("eglGetDisplay(EGL_DEFAULT_DISPLAY)");
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(c.display, &major, &minor) != EGL_TRUE) {
    c.display = EGL_NO_DISPLAY;  // nothing to terminate
    return fail("eglInitialize (for Mesa without a window system: EGL_PLATFORM=surfaceless)");
  }
  const EGLint config_attributes[] = {EGL_RED_SIZE,
                                      8,
                                      EGL_GREEN_SIZE,
                                      8,
                                      EGL_BLUE_SIZE,
                                      8,
                                      EGL_ALPHA_SIZE,
                                      8,
                                      EGL_DEPTH_SIZE,
                                      16,
                                      EGL_SURFACE_TYPE,
                                      EGL_PBUFFER_BIT,
                                      EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_ES_BIT,
                                      EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (eglChooseConfig(c.display, config_attributes, &config, 1, &configs) != EGL_TRUE || configs < 1) {
    return fail("eglChooseConfig (RGBA8, depth 16+, pbuffer, OpenGL ES 1.x)");
  }
  const EGLint surface_attributes[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
  c.surface = eglCreatePbufferSurface(c.display, config, surface_attributes);
  if (c.surface == EGL_NO_SURFACE) return fail("eglCreatePbufferSurface");
  if (eglBindAPI(EGL_OPENGL_ES_API) != EGL_TRUE) return fail("eglBindAPI(EGL_OPENGL_ES_API)");
  const EGLint context_attributes[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  c.context = eglCreateContext(c.display, config, EGL_NO_CONTEXT, context_attributes);
  if (c.context == EGL_NO_CONTEXT) return fail("eglCreateContext (EGL_CONTEXT_CLIENT_VERSION 1)");
  if (eglMakeCurrent(c.display, c.surface, c.surface, c.context) != EGL_TRUE) return fail("eglMakeCurrent");
  // Which implementation ran, for the test to check (stderr, so stdout stays comparable).
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  std::fprintf(stderr, "renderer: %s | %s\n", version ? version : "(null)", renderer ? renderer : "(null)");
  return true;
}

/// Prints `error after <what>: 0x....` with what glGetError() returns now.
/// Projection and modelview in which a vertex's x, y are the window's pixel coordinates.
inline void pixel_projection() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrthof(0.0f, static_cast<GLfloat>(kWidth), 0.0f, static_cast<GLfloat>(kHeight), -1.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

inline void check_error(const char* what) {
  std::printf("error after %s: 0x%04X\n", what, static_cast<unsigned>(glGetError()));
}

/// Whether this run leaves out the calls made through refused() (GLES1_CONFORMANCE_WITHOUT_REFUSED=1).
inline bool without_refused() {
  const char* value = std::getenv("GLES1_CONFORMANCE_WITHOUT_REFUSED");
  return value != nullptr && std::strcmp(value, "1") == 0;
}

/// Makes `call`, valid OpenGL ES 1.1 that gazelight refuses (docs/gles1.md, "What is implemented"),
/// unless without_refused(); then prints `error after <what>: ...` either way. Mesa must print
/// 0x0000; the test holds gazelight to the error it lists for the call.
template <typename Call>
void refused(const char* what, Call call) {
  if (!without_refused()) call();
  check_error(what);
}

/// Whether GL_EXTENSIONS lists `name` as a whole word.
inline bool has_extension(const char* name) {
  const auto* list = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (list == nullptr) return false;
  const size_t length = std::strlen(name);
  for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + 1, name)) {
    if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0')) return true;
  }
  return false;
}

/// Prints `extension <name>: yes|no` and returns whether it is listed.
inline bool report_extension(const char* name) {
  const bool listed = has_extension(name);
  std::printf("extension %s: %s\n", name, listed ? "yes" : "no");
  return listed;
}

/// glFinish, glReadPixels of the whole surface, and the PAM file (header comment). Returns the
/// program's exit code: 0, or 1 with a message on stderr.
inline int finish_and_write(const Context& c, const char* path) {
  glFinish();
  const size_t row_bytes = static_cast<size_t>(c.width) * 4;
  std::vector<unsigned char> pixels(row_bytes * static_cast<size_t>(c.height));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, c.width, c.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  check_error("glReadPixels");
  std::FILE* file = std::fopen(path, "wb");
  if (file == nullptr) {
    std::fprintf(stderr, "cannot write %s\n", path);
    return 1;
  }
  std::fprintf(file, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", c.width,
               c.height);
  bool ok = true;
  for (int y = c.height - 1; y >= 0 && ok; --y) {
    ok = std::fwrite(pixels.data() + static_cast<size_t>(y) * row_bytes, 1, row_bytes, file) == row_bytes;
  }
  ok = std::fclose(file) == 0 && ok;
  if (!ok) {
    std::fprintf(stderr, "cannot write %s\n", path);
    return 1;
  }
  return 0;
}

/// Runs `draw` between setup and the image: the shape of every program's main().
template <typename Draw>
int run(int argc, char** argv, Draw draw) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT.pam\n", argc > 0 ? argv[0] : "program");
    return 2;
  }
  Context c;
  if (!setup(c)) return 1;
  draw();
  return finish_and_write(c, argv[1]);
}

/// A unit sphere: stacks × slices quads as triangles, GL_UNSIGNED_SHORT indices, counter-clockwise
/// from outside. Positions equal normals.
struct Sphere {
  std::vector<GLfloat> positions;  // x y z per vertex
  std::vector<GLfloat> normals;    // x y z per vertex
  std::vector<GLushort> indices;   // three per triangle
};

inline Sphere make_sphere(int stacks, int slices) {
  Sphere s;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = std::numbers::pi * i / stacks;  // from the north pole (+y)
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / slices;
      const auto x = static_cast<GLfloat>(std::sin(theta) * std::sin(phi));
      const auto y = static_cast<GLfloat>(std::cos(theta));
      const auto z = static_cast<GLfloat>(std::sin(theta) * std::cos(phi));
      s.positions.insert(s.positions.end(), {x, y, z});
      s.normals.insert(s.normals.end(), {x, y, z});
    }
  }
  const int row = slices + 1;
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto a = static_cast<GLushort>(i * row + j);
      const auto b = static_cast<GLushort>((i + 1) * row + j);
      const auto c = static_cast<GLushort>((i + 1) * row + j + 1);
      const auto d = static_cast<GLushort>(i * row + j + 1);
      s.indices.insert(s.indices.end(), {a, b, c, a, c, d});
    }
  }
  return s;
}

/// 16.16 fixed point, rounded to nearest.
inline GLfixed to_fixed(double value) {
  return static_cast<GLfixed>(std::lround(value * 65536.0));
}

}  // namespace conformance
