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

/// Samples `texture` at (s, t). Nearest takes texel floor(s·W), floor(t·H); bilinear blends the four
/// texels around (s·W − ½, t·H − ½) with 8-bit weights, rounding to nearest. A non-finite s or t
/// reads texel (0, 0); a finite coordinate beyond ±2^24 texels is treated as 0 along its axis.
Rgba8 sample(const Texture& texture, const Sampler& sampler, float s, float t);

}  // namespace gazelight::raster
