// gazelight's lighting description as OpenGL 1.x fixed-function state (glLight, glMaterial,
// glLightModel, glColorMaterial) in the current GL context: the Mesa side of the lighting conformance tests
// and of `gazelight bench`. Built only with OSMesa (GAZELIGHT_WITH_OSMESA); not installed.
#pragma once

#include <GL/gl.h>

#include <span>

#include <glm/vec4.hpp>

#include "gazelight/lighting/types.hpp"

namespace gazelight::lighting {

/// Enables light `id` (GL_LIGHT0 + i) and sets every parameter of `light`. GL moves the position
/// and spot direction to eye space with the modelview matrix current at this call.
void load_gl_light(GLenum id, const Light& light);

/// Sets the material of `face` (GL_FRONT or GL_BACK).
void load_gl_material(GLenum face, const MaterialFace& material);

/// Sets the light model: global ambient, local viewer, two-sided lighting, colour control.
void load_gl_light_model(const LightModel& model);

/// Sets glColorMaterial's face and mode and enables or disables GL_COLOR_MATERIAL. Enabling copies
/// the current colour into the tracked terms, so set the material (with it disabled) first.
void load_gl_color_material(const ColorMaterial& color_material);

/// The state of one lit draw, in the order GL needs: lighting on, colour material off while both
/// faces' materials are set (GL ignores glMaterial for the terms it tracks), then colour material
/// as `color_material` says. The current colour it tracks is the per-vertex `vertex_colors` (as the
/// colour array) when colour material is on and there are some, else `color`; the colour array is
/// disabled otherwise.
void load_gl_lit_surface(const Material& material, const ColorMaterial& color_material,
                         std::span<const glm::vec4> vertex_colors, const glm::vec4& color);

}  // namespace gazelight::lighting
