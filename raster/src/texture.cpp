#include "gazelight/raster/texture.hpp"

#include "gazelight/raster/fixed_point.hpp"

#include <cmath>
#include <utility>

namespace gazelight::raster {

Texture::Texture(int width, int height, std::vector<Rgba8> texels)
    : width_(width), height_(height), texels_(std::move(texels)) {}

namespace {

int wrap_index(int index, int size, TextureWrap wrap) {
  if (wrap == TextureWrap::kClampToEdge) {
    return index < 0 ? 0 : (index >= size ? size - 1 : index);
  }
  const int wrapped = index % size;
  return wrapped < 0 ? wrapped + size : wrapped;
}

// A texture-space coordinate to 1/256 texels, floored; beyond ±kMaxTexelCoordinate texels it reads 0.
int32_t to_texel_fixed(float coordinate, int size) {
  const double scaled = static_cast<double>(coordinate) * size;
  if (!(scaled > -kMaxTexelCoordinate && scaled < kMaxTexelCoordinate)) return 0;
  return static_cast<int32_t>(std::floor(scaled * kTexelFractionOne));
}

}  // namespace

Rgba8 sample_fixed(const Texture& texture, const Sampler& sampler, int32_t u, int32_t v) {
  if (texture.empty()) return {255, 255, 255, 255};
  const int w = texture.width();
  const int h = texture.height();
  if (sampler.filter == TextureFilter::kNearest) {
    const int x = wrap_index(u >> kTexelFractionBits, w, sampler.wrap_s);
    const int y = wrap_index(v >> kTexelFractionBits, h, sampler.wrap_t);
    return texture.texel(x, y);
  }
  // The four texels around the point half a texel up and left; |u|, |v| < 2^31 − 2^7 leaves room.
  const int32_t us = u - kTexelFractionOne / 2;
  const int32_t vs = v - kTexelFractionOne / 2;
  const auto wx = static_cast<uint32_t>(us & (kTexelFractionOne - 1));
  const auto wy = static_cast<uint32_t>(vs & (kTexelFractionOne - 1));
  const int fx = us >> kTexelFractionBits;
  const int fy = vs >> kTexelFractionBits;
  const int x0 = wrap_index(fx, w, sampler.wrap_s);
  const int x1 = wrap_index(fx + 1, w, sampler.wrap_s);
  const int y0 = wrap_index(fy, h, sampler.wrap_t);
  const int y1 = wrap_index(fy + 1, h, sampler.wrap_t);
  const Rgba8& t00 = texture.texel(x0, y0);
  const Rgba8& t10 = texture.texel(x1, y0);
  const Rgba8& t01 = texture.texel(x0, y1);
  const Rgba8& t11 = texture.texel(x1, y1);
  // Two 8-bit lerps, each rounded to 8 bits: every product and sum fits a 16-bit lane.
  auto lerp = [](uint32_t c0, uint32_t c1, uint32_t weight) {
    return (c0 * (256 - weight) + c1 * weight + 128) >> 8;
  };
  auto blend = [&](uint8_t c00, uint8_t c10, uint8_t c01, uint8_t c11) {
    return static_cast<uint8_t>(lerp(lerp(c00, c10, wx), lerp(c01, c11, wx), wy));
  };
  return {blend(t00.r, t10.r, t01.r, t11.r), blend(t00.g, t10.g, t01.g, t11.g),
          blend(t00.b, t10.b, t01.b, t11.b), blend(t00.a, t10.a, t01.a, t11.a)};
}

Rgba8 sample(const Texture& texture, const Sampler& sampler, float s, float t) {
  if (texture.empty()) return {255, 255, 255, 255};
  if (!std::isfinite(s) || !std::isfinite(t)) return texture.texel(0, 0);
  return sample_fixed(texture, sampler, to_texel_fixed(s, texture.width()),
                      to_texel_fixed(t, texture.height()));
}

}  // namespace gazelight::raster
