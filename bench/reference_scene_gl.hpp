// The GL state under which Mesa draws the reference scene, shared by every Mesa-side benchmark so
// they all measure the same pipeline (depth test, back-face culling, smooth colour, no dither).
#pragma once

#include <GL/gl.h>

#include <glm/gtc/type_ptr.hpp>

#include "reference_scene.hpp"

namespace gazelight::bench {

/// Sets viewport, matrices, vertex/colour arrays and clear colour for drawing `scene` at width × height.
inline void apply_reference_gl_state(const ReferenceScene& scene, int width, int height) {
  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glDisable(GL_DITHER);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(glm::value_ptr(scene.projection));
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(glm::value_ptr(scene.view));
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, scene.positions.data());
  glColorPointer(4, GL_FLOAT, 0, scene.colors.data());
  glClearColor(20 / 255.0f, 20 / 255.0f, 30 / 255.0f, 1.0f);
}

}  // namespace gazelight::bench
