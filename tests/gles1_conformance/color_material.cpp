// GL_COLOR_MATERIAL (in ES 1.1 it always tracks ambient and diffuse) fed by a per-vertex colour
// array, under scales that change the normals' length: GL_NORMALIZE with a non-uniform glScalef,
// and a uniform glScalef with GL_NORMALIZE off, where the spec lights with the lengthened normals as
// they are. Also two-sided lighting on a sphere with its front half cut away by culling, so the
// inside shows back faces lit with the back material.
//
// No lit vertex colour reaches 1 in any channel: emission, ambient, diffuse and specular terms of
// every vertex sum to at most 0.88 (computed from the light, the colours and the geometry below).
// The spec clamps each lit vertex colour before interpolation (section 2.12.6); Mesa interpolates
// it unclamped and clamps per fragment, so a saturated vertex would make the two differ along the
// edge of every saturated region rather than test the lighting.
#include "conformance_program.hpp"

#include <vector>

namespace {

/// RGBA bytes per vertex from the vertex's position: a smooth rainbow over the sphere.
std::vector<GLubyte> vertex_colours(const conformance::Sphere& sphere) {
  std::vector<GLubyte> colours;
  for (size_t i = 0; i < sphere.positions.size(); i += 3) {
    const GLfloat x = sphere.positions[i];
    const GLfloat y = sphere.positions[i + 1];
    const GLfloat z = sphere.positions[i + 2];
    colours.push_back(static_cast<GLubyte>(std::lround(120.0 + 100.0 * x)));
    colours.push_back(static_cast<GLubyte>(std::lround(120.0 + 100.0 * y)));
    colours.push_back(static_cast<GLubyte>(std::lround(120.0 - 100.0 * z * 0.5 - 50.0 * x)));
    colours.push_back(255);
  }
  return colours;
}

void draw() {
  const conformance::Sphere sphere = conformance::make_sphere(16, 24);
  const std::vector<GLubyte> colours = vertex_colours(sphere);
  const auto count = static_cast<GLsizei>(sphere.indices.size());

  glClearColor(0.3f, 0.3f, 0.32f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustumf(-0.17f, 0.17f, -0.1275f, 0.1275f, 0.3f, 20.0f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  conformance::check_error("projection and depth test");

  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat light_position[] = {0.35f, 0.55f, 0.76f, 0.0f};
  const GLfloat light_diffuse[] = {0.65f, 0.65f, 0.65f, 1.0f};
  const GLfloat light_ambient[] = {0.1f, 0.1f, 0.1f, 1.0f};
  const GLfloat light_specular[] = {0.5f, 0.5f, 0.5f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
  glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
  glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
  const GLfloat material_specular[] = {0.3f, 0.3f, 0.3f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, material_specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
  conformance::check_error("light and material");

  glEnable(GL_COLOR_MATERIAL);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, sphere.positions.data());
  glNormalPointer(GL_FLOAT, 0, sphere.normals.data());
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours.data());
  conformance::check_error("GL_COLOR_MATERIAL and the colour array");

  glTranslatef(0.0f, 0.0f, -6.0f);

  // Upper left: an ellipsoid, non-uniformly scaled, with GL_NORMALIZE.
  glPushMatrix();
  glTranslatef(-1.45f, 0.72f, 0.0f);
  glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
  glScalef(1.25f, 0.55f, 0.9f);
  glEnable(GL_NORMALIZE);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, sphere.indices.data());
  glDisable(GL_NORMALIZE);
  glPopMatrix();
  conformance::check_error("ellipsoid with GL_NORMALIZE");

  // Upper right: the same sphere scaled by 0.75 with no normalization. Normals transform by the
  // inverse transpose, so they are 1/0.75 long in eye space and the sphere comes out brighter than
  // a unit-normal sphere. It has no specular term: (n · h)^shininess of so long a normal exceeds 1
  // by far, and the colour would saturate.
  const GLfloat no_specular[] = {0.0f, 0.0f, 0.0f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, no_specular);
  glPushMatrix();
  glTranslatef(1.35f, 0.72f, 0.0f);
  glScalef(0.75f, 0.75f, 0.75f);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, sphere.indices.data());
  glPopMatrix();
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, material_specular);
  conformance::check_error("scaled sphere without GL_NORMALIZE");

  // Lower left: a fixed colour per vertex with glColor4f while the colour array is off: the
  // current colour feeds COLOR_MATERIAL too.
  glDisableClientState(GL_COLOR_ARRAY);
  glColor4f(0.75f, 0.3f, 0.25f, 1.0f);
  glPushMatrix();
  glTranslatef(-1.3f, -0.85f, 0.0f);
  glScalef(0.7f, 0.7f, 0.7f);
  glEnable(GL_NORMALIZE);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, sphere.indices.data());
  glDisable(GL_NORMALIZE);
  glPopMatrix();
  conformance::check_error("glColor4f with GL_COLOR_MATERIAL");

  // Lower right: two-sided lighting. The front faces are culled, so the far inside of the sphere
  // shows; its back faces are lit with the reversed normal and the back material. COLOR_MATERIAL
  // sets both faces' ambient and diffuse, so it is turned off for this one.
  glDisable(GL_COLOR_MATERIAL);
  const GLfloat front_diffuse[] = {0.7f, 0.7f, 0.15f, 1.0f};
  const GLfloat back_ambient[] = {0.08f, 0.2f, 0.08f, 1.0f};
  const GLfloat back_diffuse[] = {0.15f, 0.75f, 0.3f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, back_ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, back_diffuse);
  glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1.0f);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glPushMatrix();
  glTranslatef(1.3f, -0.85f, 0.0f);
  glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
  glScalef(0.75f, 0.75f, 0.75f);
  glEnable(GL_RESCALE_NORMAL);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, sphere.indices.data());
  glDisable(GL_RESCALE_NORMAL);
  glPopMatrix();
  glDisable(GL_CULL_FACE);
  glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.0f);
  conformance::check_error("two-sided lighting on back faces");

  // In the middle: a small sphere with the front material only (one-sided, culled back faces).
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, front_diffuse);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glPushMatrix();
  glTranslatef(0.0f, -0.1f, 0.5f);
  glScalef(0.45f, 0.45f, 0.45f);
  glEnable(GL_NORMALIZE);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, sphere.indices.data());
  glPopMatrix();
  conformance::check_error("front-lit sphere");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
