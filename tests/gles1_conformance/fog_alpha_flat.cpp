// Fog, the alpha test and flat shading: a finely tessellated floor receding under a perspective
// projection in GL_LINEAR, GL_EXP and GL_EXP2 fog, quads whose interpolated alpha crosses the
// glAlphaFunc reference, and GL_FLAT triangles from glDrawElements with GL_UNSIGNED_BYTE indices,
// which take the colour of each triangle's last vertex. Mesa computes the fog distance from the eye
// plane (|z| in eye coordinates), one of the two choices the spec allows; the floor's triangles are
// small so that per-vertex fog (gazelight's) and per-fragment fog agree to well within the tolerance.
#include "conformance_program.hpp"

#include <vector>

namespace {

/// A floor strip in x from x0 to x1, y = -1, z from -1.5 to -31.5, as the triangles of an n × n grid
/// with a smooth colour per vertex.
void draw_floor(GLfloat x0, GLfloat x1, int n) {
  std::vector<GLfloat> positions;
  std::vector<GLubyte> colours;
  std::vector<GLushort> indices;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const GLfloat s = static_cast<GLfloat>(j) / static_cast<GLfloat>(n);
      const GLfloat t = static_cast<GLfloat>(i) / static_cast<GLfloat>(n);
      positions.insert(positions.end(), {x0 + (x1 - x0) * s, -1.0f, -1.5f - 30.0f * t});
      colours.insert(colours.end(), {static_cast<GLubyte>(std::lround(60.0 + 160.0 * s)),
                                     static_cast<GLubyte>(std::lround(150.0 + 60.0 * t)),
                                     static_cast<GLubyte>(std::lround(90.0 + 100.0 * (1.0 - s))), 255});
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const auto a = static_cast<GLushort>(i * (n + 1) + j);
      const auto b = static_cast<GLushort>(a + 1);
      const auto c = static_cast<GLushort>(a + n + 1);
      const auto d = static_cast<GLushort>(c + 1);
      indices.insert(indices.end(), {a, b, d, a, d, c});
    }
  }
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions.data());
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_SHORT, indices.data());
  glDisableClientState(GL_COLOR_ARRAY);
}

void draw() {
  glClearColor(0.12f, 0.14f, 0.25f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);

  // The lower half: three floor strips side by side, each in one fog mode.
  glViewport(0, 0, conformance::kWidth, 56);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustumf(-0.3f, 0.3f, -0.1f, 0.03125f, 0.25f, 40.0f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  conformance::check_error("the floor's projection and depth test");
  glEnable(GL_FOG);
  const GLfloat fog_colour[] = {0.85f, 0.7f, 0.55f, 1.0f};  // not the clear colour, so fog shows
  glFogfv(GL_FOG_COLOR, fog_colour);
  glFogf(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 2.0f);
  glFogf(GL_FOG_END, 24.0f);
  draw_floor(-36.0f, -10.0f, 24);
  conformance::check_error("GL_FOG GL_LINEAR");
  glFogf(GL_FOG_MODE, GL_EXP);
  glFogf(GL_FOG_DENSITY, 0.1f);
  draw_floor(-10.0f, 10.0f, 24);
  conformance::check_error("GL_FOG GL_EXP");
  glFogf(GL_FOG_MODE, GL_EXP2);
  glFogf(GL_FOG_DENSITY, 0.08f);
  draw_floor(10.0f, 36.0f, 24);
  glDisable(GL_FOG);
  glDisable(GL_DEPTH_TEST);
  conformance::check_error("GL_FOG GL_EXP2");

  // The upper half, in pixel coordinates.
  glViewport(0, 0, conformance::kWidth, conformance::kHeight);
  conformance::pixel_projection();

  // The alpha test: alpha falls from 1 to 0 across each quad; GL_GREATER 0.33 keeps the left part
  // of the first, GL_LEQUAL 0.61 the right part of the second. At both cuts the nearest pixel
  // centres' alphas are more than 1/255 from the reference.
  conformance::check_error("the upper half's projection");
  glEnable(GL_ALPHA_TEST);
  const GLfloat alpha_quad[] = {4.25f, 60.25f, 60.25f, 60.25f, 4.25f, 74.25f, 60.25f, 74.25f};
  const GLfloat alpha_colours[] = {0.9f, 0.3f, 0.2f, 1.0f, 0.9f, 0.3f, 0.2f, 0.0f,
                                   0.9f, 0.3f, 0.2f, 1.0f, 0.9f, 0.3f, 0.2f, 0.0f};
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_FLOAT, 0, alpha_colours);
  glVertexPointer(2, GL_FLOAT, 0, alpha_quad);
  glAlphaFunc(GL_GREATER, 0.33f);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  const GLfloat alpha_quad_2[] = {4.25f, 78.25f, 60.25f, 78.25f, 4.25f, 92.25f, 60.25f, 92.25f};
  glVertexPointer(2, GL_FLOAT, 0, alpha_quad_2);
  glAlphaFunc(GL_LEQUAL, 0.61f);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisable(GL_ALPHA_TEST);
  conformance::check_error("GL_ALPHA_TEST GL_GREATER and GL_LEQUAL");

  // Flat shading: a fan of four triangles from GL_UNSIGNED_BYTE indices, each triangle coloured
  // by its last vertex (the provoking vertex of OpenGL ES 1.1).
  glShadeModel(GL_FLAT);
  const GLfloat fan_positions[] = {94.25f, 76.25f, 122.75f, 62.5f, 124.6f, 88.3f,
                                   96.6f,  93.8f,  68.4f,   86.7f, 70.2f,  60.4f};
  const GLubyte fan_colours[] = {255, 255, 255, 255, 230, 40,  40, 255, 40,  220, 60,  255,
                                 50,  80,  240, 255, 240, 220, 40, 255, 200, 60,  220, 255};
  const GLubyte fan_indices[] = {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5};
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, fan_positions);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, fan_colours);
  glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_BYTE, fan_indices);
  glDisableClientState(GL_COLOR_ARRAY);
  glShadeModel(GL_SMOOTH);
  conformance::check_error("GL_FLAT with GL_UNSIGNED_BYTE indices");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
