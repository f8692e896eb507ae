// Per-fragment operations (private to raster/): texture environment, secondary colour, depth test
// and blending, all in exact 8-bit integer arithmetic.
#pragma once

#include <cstdint>

#include "gazelight/raster/pixel_format.hpp"
#include "gazelight/raster/render_state.hpp"

namespace gazelight::raster::detail {

/// round(a · b / 255) for a, b in [0, 255], exactly.
constexpr uint8_t multiply_unorm8(uint32_t a, uint32_t b) {
  const uint32_t product = a * b + 128u;
  return static_cast<uint8_t>((product + (product >> 8)) >> 8);
}

/// round(x / 255) for x in [0, 255 · 255], exactly.
constexpr uint8_t divide_by_255(uint32_t x) {
  const uint32_t biased = x + 128u;
  return static_cast<uint8_t>((biased + (biased >> 8)) >> 8);
}

/// GL's texture environment for an RGBA texture; `fragment` is the interpolated primary colour,
/// `env_color` GL_TEXTURE_ENV_COLOR (read by kBlend only).
Rgba8 apply_tex_env(TexEnv mode, Rgba8 fragment, Rgba8 texel, Rgba8 env_color = {});

/// Adds the secondary colour (saturating), alpha unchanged.
Rgba8 add_secondary(Rgba8 color, Rgba8 secondary);

/// Blends `source` over `destination` with `mode` (kOff returns source; kFactors needs the
/// factors, blend_factors()).
Rgba8 blend(BlendMode mode, Rgba8 source, Rgba8 destination);

/// GL fog: f · C + (1 − f) · fog for the colour, f an 8-bit level; alpha unchanged.
Rgba8 apply_fog(Rgba8 color, uint8_t f, Rgba8 fog);

/// GL blending with any pair of factors: each channel round((s · fs + d · fd) / 255), saturated.
Rgba8 blend_factors(BlendFactor source_factor, BlendFactor destination_factor, Rgba8 source,
                    Rgba8 destination);

/// GL's logic op of `source` with the target pixel `stored_bytes` of `format`, on the bits the format
/// stores; returns the result as a colour.
Rgba8 apply_logic_op(LogicOp op, PixelFormat format, Rgba8 source, const uint8_t* stored_bytes);

/// The channels of `result` that `write_mask` (ColorWriteBits) lets through, the others from `stored`.
Rgba8 apply_color_write_mask(uint8_t write_mask, Rgba8 result, Rgba8 stored);

/// GL depth comparison of an incoming fragment with the stored value, for one value (a bool) or for
/// vector lanes (a lane mask): the one definition both fill paths use.
template <typename Depth>
auto depth_passes(DepthFunc func, Depth fragment, Depth stored) {
  using Mask = decltype(fragment < stored);
  switch (func) {
    case DepthFunc::kNever:
      return Mask(fragment != fragment);
    case DepthFunc::kLess:
      return Mask(fragment < stored);
    case DepthFunc::kLequal:
      return Mask(fragment <= stored);
    case DepthFunc::kEqual:
      return Mask(fragment == stored);
    case DepthFunc::kGreater:
      return Mask(fragment > stored);
    case DepthFunc::kGequal:
      return Mask(fragment >= stored);
    case DepthFunc::kNotequal:
      return Mask(fragment != stored);
    case DepthFunc::kAlways:
      break;
  }
  return Mask(fragment == fragment);
}

/// GL's alpha test of an 8-bit fragment alpha against RenderState::alpha_reference, exactly.
inline bool alpha_passes(AlphaFunc func, uint8_t alpha, uint16_t reference) {
  return depth_passes(func, uint32_t{alpha} << 8, uint32_t{reference});
}

}  // namespace gazelight::raster::detail
