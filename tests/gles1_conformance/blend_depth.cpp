// Per-fragment operations in pixel coordinates (glOrthof): glClearColor and glClearDepthf, a clear
// limited by glScissor, glDepthFunc GL_LESS, GL_LEQUAL and GL_ALWAYS, glDepthMask, face culling
// with glCullFace and glFrontFace, blending with GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA, GL_ONE /
// GL_ONE and GL_ONE / GL_ZERO (the alpha channel is read back too), alpha blending of a colour per
// vertex over a destination alpha below 1, and a draw clipped by the scissor box. Quads are flat in
// z, so equal depths are equal exactly; corners sit a quarter pixel off the pixel grid. (The other
// blend functions and a partial glColorMask are in refused_features.)
#include "conformance_program.hpp"

namespace {

/// glOrthof(0, W, 0, H, -1, 1) maps z to window depth (1 - z) / 2: larger z is nearer.
void quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat z) {
  const GLfloat vertices[] = {x0, y0, z, x1, y0, z, x0, y1, z, x1, y1, z};
  glVertexPointer(3, GL_FLOAT, 0, vertices);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void triangle(const GLfloat (&xy)[6]) {
  const GLfloat vertices[] = {xy[0], xy[1], 0.0f, xy[2], xy[3], 0.0f, xy[4], xy[5], 0.0f};
  glVertexPointer(3, GL_FLOAT, 0, vertices);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

void draw() {
  conformance::pixel_projection();
  glEnableClientState(GL_VERTEX_ARRAY);

  // The whole surface to colour 1 and depth 0.6, then the top right box to colour 2 and depth 1.
  glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
  glClearDepthf(0.6f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(84, 52, 40, 40);
  glClearColor(0.35f, 0.1f, 0.1f, 0.5f);
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  conformance::check_error("glClear inside glScissor");

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glColor4f(0.85f, 0.15f, 0.1f, 1.0f);
  quad(8.25f, 8.25f, 56.25f, 56.25f, 0.2f);  // depth 0.4 passes the cleared 0.6
  // A band across the whole width at depth 0.7: behind the cleared 0.6, in front of the cleared
  // 1.0, so it shows in the scissored box only.
  glColor4f(0.2f, 0.8f, 0.3f, 1.0f);
  quad(2.25f, 62.25f, 125.75f, 70.25f, -0.4f);
  conformance::check_error("GL_LESS");
  // At the red quad's depth: GL_LESS fails where they overlap, GL_LEQUAL passes.
  glColor4f(0.15f, 0.3f, 0.9f, 1.0f);
  quad(32.25f, 20.25f, 72.25f, 36.25f, 0.2f);
  glDepthFunc(GL_LEQUAL);
  glColor4f(0.95f, 0.85f, 0.2f, 1.0f);
  quad(16.25f, 38.25f, 40.25f, 52.25f, 0.2f);
  conformance::check_error("GL_LEQUAL on equal depths");
  // GL_ALWAYS with depth writes off: drawn over everything, leaves the depth buffer as it was.
  glDepthFunc(GL_ALWAYS);
  glDepthMask(GL_FALSE);
  glColor4f(0.1f, 0.85f, 0.85f, 1.0f);
  quad(44.25f, 4.25f, 50.75f, 58.25f, -0.9f);
  conformance::check_error("GL_ALWAYS with glDepthMask GL_FALSE");
  // Depth writes still off: magenta near (depth 0.2), then white at depth 0.3 passes over it.
  glDepthFunc(GL_LESS);
  glColor4f(0.9f, 0.2f, 0.8f, 1.0f);
  quad(60.25f, 40.25f, 74.25f, 56.25f, 0.6f);
  glDepthMask(GL_TRUE);
  glColor4f(0.95f, 0.95f, 0.95f, 1.0f);
  quad(64.25f, 44.25f, 76.25f, 52.25f, 0.4f);
  conformance::check_error("glDepthMask GL_TRUE after GL_FALSE");
  glDisable(GL_DEPTH_TEST);

  // Culling: counter-clockwise is the front face by default.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glColor4f(0.9f, 0.6f, 0.1f, 1.0f);
  triangle({82.25f, 6.25f, 100.75f, 8.5f, 90.6f, 24.3f});    // counter-clockwise: drawn
  triangle({104.25f, 6.25f, 112.6f, 24.3f, 122.75f, 8.5f});  // clockwise: culled
  glFrontFace(GL_CW);
  glColor4f(0.5f, 0.9f, 0.2f, 1.0f);
  triangle({104.25f, 26.25f, 112.6f, 44.3f, 122.75f, 28.5f});  // clockwise, now the front: drawn
  triangle({82.25f, 26.25f, 100.75f, 28.5f, 90.6f, 44.3f});    // counter-clockwise: culled
  glCullFace(GL_FRONT);
  glColor4f(0.3f, 0.5f, 1.0f, 1.0f);
  triangle({84.25f, 30.25f, 98.75f, 31.5f, 90.6f, 42.3f});  // the back face, culling the front: drawn
  glCullFace(GL_FRONT_AND_BACK);
  triangle({106.25f, 10.25f, 120.75f, 11.5f, 112.6f, 22.3f});  // culled either way
  glFrontFace(GL_CCW);
  glDisable(GL_CULL_FACE);
  conformance::check_error("glCullFace and glFrontFace");

  // Blending, over the top left: alpha 0.4 over the background, additive quads that overlap
  // (and saturate in blue), and a multiply.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0.9f, 0.9f, 0.1f, 0.4f);
  quad(4.25f, 72.25f, 30.25f, 92.25f, 0.0f);
  glColor4f(0.1f, 0.9f, 0.9f, 0.7f);
  quad(18.25f, 76.25f, 40.25f, 88.25f, 0.0f);
  conformance::check_error("GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA");
  glBlendFunc(GL_ONE, GL_ONE);
  glColor4f(0.3f, 0.2f, 0.55f, 0.25f);
  quad(44.25f, 74.25f, 64.25f, 90.25f, 0.0f);
  quad(54.25f, 78.25f, 76.25f, 86.25f, 0.0f);
  conformance::check_error("GL_ONE GL_ONE");
  // GL_ONE / GL_ZERO with blending on replaces, alpha included.
  glBlendFunc(GL_ONE, GL_ZERO);
  glColor4f(0.5f, 1.0f, 0.25f, 0.8f);
  quad(36.25f, 64.75f, 58.25f, 94.25f, 0.0f);  // over both blended groups and the background
  conformance::check_error("GL_ONE GL_ZERO");

  // Alpha falling along the quad, blended over the scissored box, whose alpha is 0.5 (1 under the
  // green band): the destination alpha becomes As² + Ad (1 - As).
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const GLfloat ramp[] = {88.25f, 56.25f, 100.25f, 56.25f, 88.25f, 88.25f, 100.25f, 88.25f};
  const GLubyte ramp_colours[] = {255, 190, 40, 255, 255, 190, 40, 255, 60, 230, 255, 30, 60, 230, 255, 30};
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, ramp);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, ramp_colours);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisable(GL_BLEND);
  conformance::check_error("GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA of a colour array over alpha 0.5");

  // A quad larger than the scissor box, drawn inside it only.
  glEnable(GL_SCISSOR_TEST);
  glScissor(104, 74, 17, 12);
  glColor4f(0.95f, 0.6f, 0.8f, 1.0f);
  quad(70.25f, 50.25f, 126.75f, 94.25f, 0.0f);
  glDisable(GL_SCISSOR_TEST);
  conformance::check_error("glScissor on a draw");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
