// Fixed-function lighting on three tessellated spheres under a perspective projection: a
// directional light, a positional light with constant, linear and quadratic attenuation, a spot
// light, the light model ambient, materials with specular highlights, shininess and emission, and
// the depth test where the spheres overlap. Per-vertex (Gouraud) lighting, as the spec has it.
//
// No lit vertex colour reaches 1 in any channel: emission, ambient, diffuse and specular terms of
// every vertex sum to at most 0.89 (computed from the lights, materials and geometry below). The
// spec clamps each lit vertex colour before interpolation (section 2.12.6); Mesa interpolates it
// unclamped and clamps per fragment, so a saturated vertex would make the two differ along the
// edge of every saturated region rather than test the lighting.
#include "conformance_program.hpp"

namespace {

void set_material(const GLfloat ambient[4], const GLfloat diffuse[4], const GLfloat specular[4],
                  const GLfloat emission[4], GLfloat shininess) {
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

void draw() {
  const conformance::Sphere sphere = conformance::make_sphere(18, 28);

  glViewport(0, 0, conformance::kWidth, conformance::kHeight);
  glClearColor(0.05f, 0.07f, 0.12f, 1.0f);
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  conformance::check_error("glClear");

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustumf(-0.1375f, 0.1375f, -0.1031f, 0.1031f, 0.25f, 30.0f);  // a little wider than 4:3
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  conformance::check_error("glFrustumf and glLoadIdentity");

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_LIGHTING);
  glShadeModel(GL_SMOOTH);
  const GLfloat model_ambient[] = {0.12f, 0.10f, 0.14f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
  conformance::check_error("glLightModelfv GL_LIGHT_MODEL_AMBIENT");

  // Lights are given with the modelview matrix at identity: their positions are eye coordinates.
  // LIGHT0: directional, from the upper left and in front.
  glEnable(GL_LIGHT0);
  const GLfloat light0_position[] = {-0.45f, 0.6f, 0.75f, 0.0f};
  const GLfloat light0_diffuse[] = {0.7f, 0.68f, 0.6f, 1.0f};
  const GLfloat light0_specular[] = {0.9f, 0.9f, 0.85f, 1.0f};
  const GLfloat light0_ambient[] = {0.05f, 0.05f, 0.05f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light0_position);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, light0_diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, light0_specular);
  glLightfv(GL_LIGHT0, GL_AMBIENT, light0_ambient);
  conformance::check_error("GL_LIGHT0 directional");

  // LIGHT1: a reddish point light to the right, attenuated.
  glEnable(GL_LIGHT1);
  const GLfloat light1_position[] = {2.6f, -0.4f, -3.2f, 1.0f};
  const GLfloat light1_diffuse[] = {0.75f, 0.28f, 0.2f, 1.0f};
  const GLfloat light1_specular[] = {0.7f, 0.42f, 0.35f, 1.0f};
  glLightfv(GL_LIGHT1, GL_POSITION, light1_position);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, light1_diffuse);
  glLightfv(GL_LIGHT1, GL_SPECULAR, light1_specular);
  glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.6f);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.15f);
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.05f);
  conformance::check_error("GL_LIGHT1 point with attenuation");

  // LIGHT2: a greenish-blue spot from above, aimed between the left and middle spheres.
  glEnable(GL_LIGHT2);
  const GLfloat light2_position[] = {-0.6f, 2.8f, -3.6f, 1.0f};
  const GLfloat light2_direction[] = {-0.15f, -1.0f, -0.55f};
  const GLfloat light2_diffuse[] = {0.2f, 0.9f, 0.8f, 1.0f};
  const GLfloat light2_specular[] = {0.3f, 1.0f, 0.9f, 1.0f};
  glLightfv(GL_LIGHT2, GL_POSITION, light2_position);
  glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, light2_direction);
  glLightfv(GL_LIGHT2, GL_DIFFUSE, light2_diffuse);
  glLightfv(GL_LIGHT2, GL_SPECULAR, light2_specular);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 33.0f);
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 6.0f);
  glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.08f);
  conformance::check_error("GL_LIGHT2 spot");

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, sphere.positions.data());
  glNormalPointer(GL_FLOAT, 0, sphere.normals.data());
  conformance::check_error("glVertexPointer and glNormalPointer");
  const auto count = static_cast<GLsizei>(sphere.indices.size());

  glTranslatef(0.0f, -0.1f, -5.0f);  // the scene's centre
  glRotatef(12.0f, 1.0f, 0.0f, 0.0f);

  // Left: a dull blue sphere with a broad highlight.
  glPushMatrix();
  glTranslatef(-1.25f, 0.15f, 0.3f);
  glRotatef(35.0f, 0.3f, 1.0f, 0.2f);
  const GLfloat blue_ambient[] = {0.12f, 0.16f, 0.34f, 1.0f};
  const GLfloat blue_diffuse[] = {0.22f, 0.3f, 0.62f, 1.0f};
  const GLfloat blue_specular[] = {0.3f, 0.3f, 0.3f, 1.0f};
  const GLfloat no_emission[] = {0.0f, 0.0f, 0.0f, 1.0f};
  set_material(blue_ambient, blue_diffuse, blue_specular, no_emission, 12.0f);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, sphere.indices.data());
  glPopMatrix();
  conformance::check_error("left sphere");

  // Middle, in front of the other two and overlapping both: shiny white with a tight highlight.
  glPushMatrix();
  glTranslatef(0.05f, -0.05f, 0.9f);
  glScalef(0.8f, 0.8f, 0.8f);
  glEnable(GL_RESCALE_NORMAL);  // the uniform scale would otherwise shorten the normals
  const GLfloat white_ambient[] = {0.15f, 0.15f, 0.15f, 1.0f};
  const GLfloat white_diffuse[] = {0.55f, 0.55f, 0.52f, 1.0f};
  const GLfloat white_specular[] = {0.5f, 0.5f, 0.5f, 1.0f};
  set_material(white_ambient, white_diffuse, white_specular, no_emission, 64.0f);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, sphere.indices.data());
  glDisable(GL_RESCALE_NORMAL);
  glPopMatrix();
  conformance::check_error("middle sphere");

  // Right, partly behind the middle one: a warm sphere that glows (emission) with a soft highlight.
  glPushMatrix();
  glTranslatef(1.3f, 0.3f, -0.4f);
  glRotatef(-50.0f, 0.0f, 1.0f, 0.0f);
  const GLfloat warm_ambient[] = {0.22f, 0.15f, 0.08f, 1.0f};
  const GLfloat warm_diffuse[] = {0.55f, 0.4f, 0.15f, 1.0f};
  const GLfloat warm_specular[] = {0.35f, 0.3f, 0.2f, 1.0f};
  const GLfloat warm_emission[] = {0.08f, 0.03f, 0.0f, 1.0f};
  set_material(warm_ambient, warm_diffuse, warm_specular, warm_emission, 24.0f);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, sphere.indices.data());
  glPopMatrix();
  conformance::check_error("right sphere");

  // A flattened sphere below the others as a floor, drawn with GL_LEQUAL.
  glDepthFunc(GL_LEQUAL);
  glPushMatrix();
  glTranslatef(0.0f, -1.45f, 0.0f);
  glScalef(3.2f, 0.25f, 2.0f);
  glEnable(GL_NORMALIZE);  // a non-uniform scale
  const GLfloat floor_ambient[] = {0.2f, 0.22f, 0.2f, 1.0f};
  const GLfloat floor_diffuse[] = {0.45f, 0.5f, 0.45f, 1.0f};
  const GLfloat floor_specular[] = {0.2f, 0.2f, 0.2f, 1.0f};
  set_material(floor_ambient, floor_diffuse, floor_specular, no_emission, 8.0f);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, sphere.indices.data());
  glDisable(GL_NORMALIZE);
  glPopMatrix();
  conformance::check_error("floor");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
