// Pixel formats of colour render targets and their conversions to and from 8-bit RGBA.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace gazelight::raster {

/// Memory layout of one pixel of a colour buffer.
enum class PixelFormat : uint8_t {
  /// Four bytes R, G, B, A in memory order (as PNG and GL_RGBA/GL_UNSIGNED_BYTE).
  kRgba8888,
  /// One little-endian uint32 0xXXRRGGBB: bytes B, G, R, X in memory (fbdev and DRM XRGB8888).
  /// The X byte is written as 0xFF.
  kXrgb8888,
  /// One little-endian uint16: red in bits 15..11, green 10..5, blue 4..0 (fbdev and DRM RGB565).
  kRgb565,
};

/// Bytes one pixel of `format` occupies.
constexpr int bytes_per_pixel(PixelFormat format) {
  return format == PixelFormat::kRgb565 ? 2 : 4;
}

/// Parses "rgba8888", "xrgb8888" or "rgb565".
std::optional<PixelFormat> parse_pixel_format(std::string_view name);
/// The name parse_pixel_format() accepts for `format`.
std::string_view pixel_format_name(PixelFormat format);

/// An 8-bit-per-channel colour, the rasterizer's internal fragment colour.
struct Rgba8 {
  uint8_t r = 0;
  uint8_t g = 0;
  uint8_t b = 0;
  uint8_t a = 0;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

/// Writes `c` at `dst` in `format`. RGB565 rounds each channel to nearest; alpha is dropped by
/// formats without it.
void store_pixel(PixelFormat format, uint8_t* dst, Rgba8 c);
/// Reads the pixel at `src`. RGB565 expands by bit replication; formats without alpha read 255.
Rgba8 load_pixel(PixelFormat format, const uint8_t* src);

}  // namespace gazelight::raster
