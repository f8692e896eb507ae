// A lit scene given through the fixed-point (`x`) entry points of the Common profile and integer
// vertex arrays: glClearColorx, glClearDepthx, glFrustumx, glLoadMatrixx, glMultMatrixx,
// glTranslatex, glRotatex, glScalex, glLightxv, glLightx, glLightModelxv, glMaterialxv,
// glMaterialx, glColor4x, glNormal3x, GL_FIXED position, normal and colour arrays, GL_SHORT positions
// with GL_BYTE normals, and GL_BYTE positions.
//
// No lit vertex colour reaches 1 in any channel: emission, ambient, diffuse and specular terms of
// every vertex sum to at most 0.92 (computed from the lights, materials and geometry below). The
// spec clamps each lit vertex colour before interpolation (section 2.12.6); Mesa interpolates it
// unclamped and clamps per fragment, so a saturated vertex would make the two differ along the
// edge of every saturated region rather than test the lighting.
#include "conformance_program.hpp"

#include <vector>

namespace {

using conformance::to_fixed;

std::vector<GLfixed> fixed_array(const std::vector<GLfloat>& values) {
  std::vector<GLfixed> out;
  out.reserve(values.size());
  for (const GLfloat v : values) out.push_back(to_fixed(v));
  return out;
}

void light(GLenum light, GLenum pname, double a, double b, double c, double d) {
  const GLfixed values[] = {to_fixed(a), to_fixed(b), to_fixed(c), to_fixed(d)};
  glLightxv(light, pname, values);
}

void material(GLenum pname, double r, double g, double b, double a) {
  const GLfixed values[] = {to_fixed(r), to_fixed(g), to_fixed(b), to_fixed(a)};
  glMaterialxv(GL_FRONT_AND_BACK, pname, values);
}

void draw() {
  const conformance::Sphere sphere = conformance::make_sphere(16, 24);
  const std::vector<GLfixed> positions = fixed_array(sphere.positions);
  const std::vector<GLfixed> normals = fixed_array(sphere.normals);
  const auto count = static_cast<GLsizei>(sphere.indices.size());

  glClearColorx(to_fixed(0.08), to_fixed(0.1), to_fixed(0.09), to_fixed(1.0));
  glClearDepthx(to_fixed(1.0));
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  conformance::check_error("glClearColorx and glClearDepthx");

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustumx(to_fixed(-0.16), to_fixed(0.16), to_fixed(-0.12), to_fixed(0.12), to_fixed(0.3), to_fixed(25.0));
  glMatrixMode(GL_MODELVIEW);
  const GLfixed identity[16] = {to_fixed(1), 0, 0,           0, 0, to_fixed(1), 0, 0,
                                0,           0, to_fixed(1), 0, 0, 0,           0, to_fixed(1)};
  glLoadMatrixx(identity);
  glEnable(GL_DEPTH_TEST);
  conformance::check_error("glFrustumx and glLoadMatrixx");

  glEnable(GL_LIGHTING);
  const GLfixed model_ambient[] = {to_fixed(0.1), to_fixed(0.1), to_fixed(0.12), to_fixed(1.0)};
  glLightModelxv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
  glEnable(GL_LIGHT0);
  light(GL_LIGHT0, GL_POSITION, 0.5, 0.6, 0.62, 0.0);
  light(GL_LIGHT0, GL_DIFFUSE, 0.75, 0.72, 0.68, 1.0);
  light(GL_LIGHT0, GL_SPECULAR, 0.8, 0.8, 0.8, 1.0);
  glEnable(GL_LIGHT1);
  light(GL_LIGHT1, GL_POSITION, -2.4, 0.8, -3.0, 1.0);
  light(GL_LIGHT1, GL_DIFFUSE, 0.3, 0.5, 1.0, 1.0);
  light(GL_LIGHT1, GL_SPECULAR, 0.4, 0.6, 1.0, 1.0);
  glLightx(GL_LIGHT1, GL_CONSTANT_ATTENUATION, to_fixed(0.5));
  glLightx(GL_LIGHT1, GL_LINEAR_ATTENUATION, to_fixed(0.2));
  glLightx(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, to_fixed(0.04));
  glEnable(GL_LIGHT2);
  light(GL_LIGHT2, GL_POSITION, 1.5, 2.5, -4.0, 1.0);
  light(GL_LIGHT2, GL_SPOT_DIRECTION, -0.3, -1.0, -0.4, 0.0);  // the fourth value is not read
  light(GL_LIGHT2, GL_DIFFUSE, 0.6, 0.35, 0.15, 1.0);
  glLightx(GL_LIGHT2, GL_SPOT_CUTOFF, to_fixed(28.0));
  glLightx(GL_LIGHT2, GL_SPOT_EXPONENT, to_fixed(4.0));
  conformance::check_error("glLightModelxv, glLightxv and glLightx");

  glTranslatex(to_fixed(0.0), to_fixed(0.0), to_fixed(-5.5));
  glRotatex(to_fixed(10.0), to_fixed(1.0), 0, 0);

  // Left: GL_FIXED positions and normals, material through glMaterialxv and glMaterialx.
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FIXED, 0, positions.data());
  glNormalPointer(GL_FIXED, 0, normals.data());
  material(GL_AMBIENT, 0.18, 0.1, 0.1, 1.0);
  material(GL_DIFFUSE, 0.6, 0.22, 0.22, 1.0);
  material(GL_SPECULAR, 0.45, 0.45, 0.45, 1.0);
  material(GL_EMISSION, 0.05, 0.0, 0.02, 1.0);
  glMaterialx(GL_FRONT_AND_BACK, GL_SHININESS, to_fixed(40.0));
  glPushMatrix();
  glTranslatex(to_fixed(-1.2), to_fixed(0.25), to_fixed(0.0));
  glRotatex(to_fixed(-30.0), 0, to_fixed(1.0), 0);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, sphere.indices.data());
  glPopMatrix();
  conformance::check_error("GL_FIXED sphere");

  // Right: glMultMatrixx with a scale and a translation, GL_COLOR_MATERIAL from a GL_FIXED colour
  // array, GL_NORMALIZE for the non-uniform scale.
  std::vector<GLfixed> colours;
  for (size_t i = 0; i < sphere.positions.size(); i += 3) {
    colours.insert(colours.end(), {to_fixed(0.4 + 0.24 * sphere.positions[i + 1]), to_fixed(0.5),
                                   to_fixed(0.36 - 0.26 * sphere.positions[i]), to_fixed(1.0)});
  }
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_FIXED, 0, colours.data());
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_NORMALIZE);
  material(GL_SPECULAR, 0.2, 0.2, 0.2, 1.0);
  glMaterialx(GL_FRONT_AND_BACK, GL_SHININESS, to_fixed(12.0));
  // Column-major: x scaled by 0.8, y by 1.1, z by 0.9, then moved by (1.2, 0.15, -0.3).
  const GLfixed scale_move[16] = {to_fixed(0.8),
                                  0,
                                  0,
                                  0,
                                  0,
                                  to_fixed(1.1),
                                  0,
                                  0,
                                  0,
                                  0,
                                  to_fixed(0.9),
                                  0,
                                  to_fixed(1.2),
                                  to_fixed(0.15),
                                  to_fixed(-0.3),
                                  to_fixed(1.0)};
  glPushMatrix();
  glMultMatrixx(scale_move);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, sphere.indices.data());
  glPopMatrix();
  glDisable(GL_NORMALIZE);
  glDisable(GL_COLOR_MATERIAL);
  glDisableClientState(GL_COLOR_ARRAY);
  conformance::check_error("glMultMatrixx and a GL_FIXED colour array");

  // A floor: GL_SHORT positions scaled with glScalex, GL_BYTE normals (normalized to [-1, 1]).
  const GLshort floor_positions[] = {-3, 0, -2, 3, 0, -2, -3, 0, 2, 3, 0, 2};
  const GLbyte floor_normals[] = {0, 127, 0, 20, 120, 0, -20, 120, 10, 0, 127, 0};
  glVertexPointer(3, GL_SHORT, 0, floor_positions);
  glNormalPointer(GL_BYTE, 0, floor_normals);
  material(GL_AMBIENT, 0.2, 0.2, 0.2, 1.0);
  material(GL_DIFFUSE, 0.5, 0.55, 0.5, 1.0);
  material(GL_SPECULAR, 0.0, 0.0, 0.0, 1.0);
  material(GL_EMISSION, 0.0, 0.0, 0.0, 1.0);
  glPushMatrix();
  glTranslatex(0, to_fixed(-1.1), 0);
  glScalex(to_fixed(1.1), to_fixed(1.0), to_fixed(0.9));
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glPopMatrix();
  conformance::check_error("GL_SHORT positions and GL_BYTE normals");

  // A constant normal from glNormal3x (the normal array off) on a GL_BYTE triangle, scaled in x and
  // y only, so that the normal stays unit length with GL_NORMALIZE off.
  glDisableClientState(GL_NORMAL_ARRAY);
  glNormal3x(0, 0, to_fixed(1.0));
  material(GL_DIFFUSE, 0.2, 0.8, 0.4, 1.0);
  const GLbyte triangle_positions[] = {-1, 1, 0, 1, 1, 0, 0, 3, 0};
  glPushMatrix();
  glTranslatex(to_fixed(0.05), to_fixed(-0.2), to_fixed(0.6));
  glScalex(to_fixed(0.45), to_fixed(0.45), to_fixed(1.0));
  glVertexPointer(3, GL_BYTE, 0, triangle_positions);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glPopMatrix();
  conformance::check_error("glNormal3x and GL_BYTE positions");

  // Unlit, with glColor4x: a thin bar along the bottom.
  glDisable(GL_LIGHTING);
  glColor4x(to_fixed(0.9), to_fixed(0.8), to_fixed(0.3), to_fixed(1.0));
  const GLfixed bar[] = {to_fixed(-0.5),   to_fixed(-0.371), to_fixed(-1.0),  to_fixed(0.5),
                         to_fixed(-0.371), to_fixed(-1.0),   to_fixed(-0.5),  to_fixed(-0.35),
                         to_fixed(-1.0),   to_fixed(0.5),    to_fixed(-0.35), to_fixed(-1.0)};
  glLoadIdentity();
  glVertexPointer(3, GL_FIXED, 0, bar);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  conformance::check_error("glColor4x unlit");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
