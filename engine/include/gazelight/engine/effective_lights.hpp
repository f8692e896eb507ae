// The GL lights the frame loop hands to lighting/ each eye, built from the scene's descriptions:
// the head lamp's base light, and a light's colours scaled by its controller's intensity. Public so
// that a reference renderer (the Mesa rows of `gazelight bench`) gives GL exactly the same lights.
#pragma once

#include "gazelight/lighting/types.hpp"
#include "gazelight/scene/scene_graph_desc.hpp"

namespace gazelight::engine {

/// The head lamp before its intensity is applied: a spot light in eye space at the eye, pointing
/// down −z, with no specular colour. A cutoff of 90° or more means no cone (GL's 180°).
lighting::Light head_lamp_light(const scene::HeadLampDesc& desc);

/// `base` with its ambient, diffuse and specular colours (not their alpha) times `factor`.
/// A negative factor gives a negative light (the head lamp).
lighting::Light scaled_light(const lighting::Light& base, float factor);

}  // namespace gazelight::engine
