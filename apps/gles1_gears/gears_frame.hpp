// The gears' GL ES state and one eye's draw calls, shared by gazelight-gears and the benchmark
// that measures the GL ES layer (bench/gles1_bench.cpp).
#pragma once

#include <GLES/gl.h>

#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "gazelight/gles1/stereo.h"
#include "gear_mesh.hpp"

namespace gazelight::gears {

/// Depth test, back-face culling, one light, normalised normals, vertex and normal arrays.
inline void set_up_gl_state() {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
}

/// Draws `gears` for `eye` at `angle_deg` (degrees the first gear has turned).
inline void draw_eye(const std::vector<Gear>& gears, const gazelight_stereo_eye& eye, float angle_deg) {
  glViewport(eye.viewport[0], eye.viewport[1], eye.viewport[2], eye.viewport[3]);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(eye.projection);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(eye.head_to_eye);
  glLightfv(GL_LIGHT0, GL_POSITION, kLightPosition.data());
  for (const Gear& gear : gears) {
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, gear.color.data());
    glPushMatrix();
    glMultMatrixf(glm::value_ptr(gear_model(gear, angle_deg)));
    glVertexPointer(3, GL_FLOAT, 0, gear.mesh.positions.data());
    glNormalPointer(GL_FLOAT, 0, gear.mesh.normals.data());
    glDrawArrays(GL_TRIANGLES, 0, gear.mesh.count());
    glPopMatrix();
  }
}

}  // namespace gazelight::gears
