// Range checks of lighting parameters, as GL's GL_INVALID_VALUE checks plus finiteness. Each error
// message starts with the caller's label (e.g. `light 2 "head lamp"` or `/materials/brass/front`)
// and names the parameter, its value and the allowed range.
#pragma once

#include <string_view>

#include "gazelight/core/result.hpp"
#include "gazelight/lighting/types.hpp"

namespace gazelight::lighting {

/// Shininess in [0, 128]; every value finite.
Status validate_material_face(const MaterialFace& face, std::string_view label);
/// Every value finite.
Status validate_light_model(const LightModel& model, std::string_view label);
/// Spot exponent in [0, 128], cutoff in [0, 90] or 180, attenuations ≥ 0 and not all zero for a
/// positional light, every value finite.
Status validate_light(const Light& light, std::string_view label);

}  // namespace gazelight::lighting
