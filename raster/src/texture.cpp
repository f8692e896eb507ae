#include "gazelight/raster/texture.hpp"

#include <cmath>
#include <utility>

namespace gazelight::raster {

Texture::Texture(int width, int height, std::vector<Rgba8> texels)
    : width_(width), height_(height), texels_(std::move(texels)) {}

namespace {

// Texel coordinates are kept well inside int range; beyond ±2^24 a float has no fractional bits.
constexpr float kCoordinateLimit = 16777216.0f;

// Scales a texture coordinate to texels; NaN, infinities and absurd magnitudes read texel 0.
float to_texel_space(float coordinate, int size, float offset) {
  const float scaled = coordinate * static_cast<float>(size) - offset;
  return (scaled > -kCoordinateLimit && scaled < kCoordinateLimit) ? scaled : 0.0f;
}

int wrap_index(int index, int size, TextureWrap wrap) {
  if (wrap == TextureWrap::kClampToEdge) {
    return index < 0 ? 0 : (index >= size ? size - 1 : index);
  }
  const int wrapped = index % size;
  return wrapped < 0 ? wrapped + size : wrapped;
}

}  // namespace

Rgba8 sample(const Texture& texture, const Sampler& sampler, float s, float t) {
  const int w = texture.width();
  const int h = texture.height();
  if (texture.empty()) return {255, 255, 255, 255};
  if (!std::isfinite(s) || !std::isfinite(t)) return texture.texel(0, 0);
  if (sampler.filter == TextureFilter::kNearest) {
    const int x = wrap_index(static_cast<int>(std::floor(to_texel_space(s, w, 0.0f))), w, sampler.wrap_s);
    const int y = wrap_index(static_cast<int>(std::floor(to_texel_space(t, h, 0.0f))), h, sampler.wrap_t);
    return texture.texel(x, y);
  }
  const float fs = to_texel_space(s, w, 0.5f);
  const float ft = to_texel_space(t, h, 0.5f);
  const float floor_s = std::floor(fs);
  const float floor_t = std::floor(ft);
  // 8-bit weights: the fraction truncated to 1/256 (0..255).
  const auto wx = static_cast<uint32_t>((fs - floor_s) * 256.0f);
  const auto wy = static_cast<uint32_t>((ft - floor_t) * 256.0f);
  const int x0 = wrap_index(static_cast<int>(floor_s), w, sampler.wrap_s);
  const int x1 = wrap_index(static_cast<int>(floor_s) + 1, w, sampler.wrap_s);
  const int y0 = wrap_index(static_cast<int>(floor_t), h, sampler.wrap_t);
  const int y1 = wrap_index(static_cast<int>(floor_t) + 1, h, sampler.wrap_t);
  const Rgba8& t00 = texture.texel(x0, y0);
  const Rgba8& t10 = texture.texel(x1, y0);
  const Rgba8& t01 = texture.texel(x0, y1);
  const Rgba8& t11 = texture.texel(x1, y1);
  auto blend = [&](uint8_t c00, uint8_t c10, uint8_t c01, uint8_t c11) {
    const uint32_t top = c00 * (256 - wx) + c10 * wx;
    const uint32_t bottom = c01 * (256 - wx) + c11 * wx;
    return static_cast<uint8_t>((top * (256 - wy) + bottom * wy + 32768u) >> 16);
  };
  return {blend(t00.r, t10.r, t01.r, t11.r), blend(t00.g, t10.g, t01.g, t11.g),
          blend(t00.b, t10.b, t01.b, t11.b), blend(t00.a, t10.a, t01.a, t11.a)};
}

}  // namespace gazelight::raster
