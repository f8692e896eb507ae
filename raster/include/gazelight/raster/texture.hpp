// RGBA8 textures and their sampling (nearest and bilinear, repeat and clamp-to-edge).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "gazelight/raster/pixel_format.hpp"

namespace gazelight::raster {

enum class TextureFilter : uint8_t { kNearest, kBilinear };
enum class TextureWrap : uint8_t { kRepeat, kClampToEdge };

/// An RGBA8 image; texel (0, 0) is the first row in memory and maps to t = 0 (GL's convention:
/// images loaded top row first must be flipped by the loader if t = 0 should be the bottom).
class Texture {
 public:
  Texture() = default;
  /// Takes width × height texels, row after row.
  Texture(int width, int height, std::vector<Rgba8> texels);

  int width() const { return width_; }
  int height() const { return height_; }
  const Rgba8& texel(int x, int y) const { return texels_[static_cast<size_t>(y) * width_ + x]; }
  bool empty() const { return texels_.empty(); }
  /// Every texel, row after row, for rewriting the image in place (a live video texture): the size
  /// stays fixed and nothing is allocated. Not while a draw call samples this texture.
  std::span<Rgba8> texels_for_update() { return texels_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<Rgba8> texels_;
};

/// How a texture is read.
struct Sampler {
  TextureFilter filter = TextureFilter::kNearest;
  TextureWrap wrap_s = TextureWrap::kRepeat;
  TextureWrap wrap_t = TextureWrap::kRepeat;
};

/// Samples `texture` at texel coordinates (u, v) in 1/256 texel (u = s · width · 256): the pixel
/// stage's sampler. Nearest takes texel (u >> 8, v >> 8); bilinear blends the four texels around
/// (u − 128, v − 128) with the low 8 bits as weights: lerp(lerp(c00, c10, wx), lerp(c01, c11, wx), wy)
/// with lerp(a, b, w) = (a·(256 − w) + b·w + 128) >> 8, so each step rounds to 8 bits and fits
/// 16-bit lanes (GL hardware's 8-bit sub-texel precision). Wrap modes apply to the texel indices. An empty
/// texture samples as white.
Rgba8 sample_fixed(const Texture& texture, const Sampler& sampler, int32_t u, int32_t v);

/// Samples `texture` at (s, t) in texture space: sample_fixed() at floor(s · width · 256),
/// floor(t · height · 256). A non-finite s or t reads texel (0, 0); a finite coordinate beyond
/// ±2^22 texels is treated as 0 along its axis.
Rgba8 sample(const Texture& texture, const Sampler& sampler, float s, float t);

}  // namespace gazelight::raster
