#include "fragment.hpp"

#include <algorithm>

namespace gazelight::raster::detail {

Rgba8 apply_tex_env(TexEnv mode, Rgba8 fragment, Rgba8 texel) {
  switch (mode) {
    case TexEnv::kReplace:
      return texel;
    case TexEnv::kModulate:
      return {multiply_unorm8(fragment.r, texel.r), multiply_unorm8(fragment.g, texel.g),
              multiply_unorm8(fragment.b, texel.b), multiply_unorm8(fragment.a, texel.a)};
    case TexEnv::kDecal: {
      const uint32_t keep = 255u - texel.a;
      return {divide_by_255(fragment.r * keep + texel.r * texel.a),
              divide_by_255(fragment.g * keep + texel.g * texel.a),
              divide_by_255(fragment.b * keep + texel.b * texel.a), fragment.a};
    }
  }
  return fragment;
}

Rgba8 add_secondary(Rgba8 color, Rgba8 secondary) {
  auto add = [](uint8_t a, uint8_t b) { return static_cast<uint8_t>(std::min(255, a + b)); };
  return {add(color.r, secondary.r), add(color.g, secondary.g), add(color.b, secondary.b), color.a};
}

Rgba8 blend(BlendMode mode, Rgba8 source, Rgba8 destination) {
  switch (mode) {
    case BlendMode::kOff:
      return source;
    case BlendMode::kAlpha: {
      const uint32_t a = source.a;
      const uint32_t keep = 255u - a;
      return {divide_by_255(source.r * a + destination.r * keep),
              divide_by_255(source.g * a + destination.g * keep),
              divide_by_255(source.b * a + destination.b * keep),
              divide_by_255(source.a * a + destination.a * keep)};
    }
    case BlendMode::kAdditive: {
      auto add = [](uint8_t s, uint8_t d) { return static_cast<uint8_t>(std::min(255, s + d)); };
      return {add(source.r, destination.r), add(source.g, destination.g), add(source.b, destination.b),
              add(source.a, destination.a)};
    }
  }
  return source;
}

}  // namespace gazelight::raster::detail
