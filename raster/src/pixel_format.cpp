#include "gazelight/raster/pixel_format.hpp"

#include <cstring>

namespace gazelight::raster {

std::optional<PixelFormat> parse_pixel_format(std::string_view name) {
  if (name == "rgba8888") return PixelFormat::kRgba8888;
  if (name == "xrgb8888") return PixelFormat::kXrgb8888;
  if (name == "rgb565") return PixelFormat::kRgb565;
  return std::nullopt;
}

std::string_view pixel_format_name(PixelFormat format) {
  switch (format) {
    case PixelFormat::kRgba8888:
      return "rgba8888";
    case PixelFormat::kXrgb8888:
      return "xrgb8888";
    case PixelFormat::kRgb565:
      return "rgb565";
  }
  return "unknown";
}

namespace {
// Round-to-nearest narrowing of an 8-bit channel to `bits` bits.
constexpr uint32_t narrow_channel(uint8_t value, uint32_t max) {
  return (value * max + 127u) / 255u;
}
}  // namespace

void store_pixel(PixelFormat format, uint8_t* dst, Rgba8 c) {
  switch (format) {
    case PixelFormat::kRgba8888:
      dst[0] = c.r;
      dst[1] = c.g;
      dst[2] = c.b;
      dst[3] = c.a;
      return;
    case PixelFormat::kXrgb8888:
      dst[0] = c.b;
      dst[1] = c.g;
      dst[2] = c.r;
      dst[3] = 0xFF;
      return;
    case PixelFormat::kRgb565: {
      const auto packed = static_cast<uint16_t>((narrow_channel(c.r, 31) << 11) |
                                                (narrow_channel(c.g, 63) << 5) | narrow_channel(c.b, 31));
      dst[0] = static_cast<uint8_t>(packed & 0xFF);
      dst[1] = static_cast<uint8_t>(packed >> 8);
      return;
    }
  }
}

Rgba8 load_pixel(PixelFormat format, const uint8_t* src) {
  switch (format) {
    case PixelFormat::kRgba8888:
      return {src[0], src[1], src[2], src[3]};
    case PixelFormat::kXrgb8888:
      return {src[2], src[1], src[0], 0xFF};
    case PixelFormat::kRgb565: {
      const uint32_t packed = src[0] | (uint32_t{src[1]} << 8);
      const uint32_t r5 = packed >> 11;
      const uint32_t g6 = (packed >> 5) & 0x3F;
      const uint32_t b5 = packed & 0x1F;
      // Bit replication maps 0 → 0 and the maximum → 255 exactly.
      return {static_cast<uint8_t>((r5 << 3) | (r5 >> 2)), static_cast<uint8_t>((g6 << 2) | (g6 >> 4)),
              static_cast<uint8_t>((b5 << 3) | (b5 >> 2)), 0xFF};
    }
  }
  return {};
}

}  // namespace gazelight::raster
