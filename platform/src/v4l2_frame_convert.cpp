// Captured frames to RGBA texels: BT.601 YUYV → RGB in integers, RGB repacking, mean luminance.
#include <algorithm>
#include <bit>
#include <cstring>

#include "gazelight/platform/video_convert.hpp"

namespace gazelight::platform {
namespace {

// 8.8 fixed-point BT.601 limited-range coefficients (see video_convert.hpp for their origin).
constexpr int kLumaScale = 298;
constexpr int kRedFromV = 409;
constexpr int kGreenFromU = 100;
constexpr int kGreenFromV = 208;
constexpr int kBlueFromU = 516;
constexpr int kRound = 128;

// yuyv_to_rgba_row() packs texels into little-endian words.
static_assert(std::endian::native == std::endian::little, "YUYV conversion assumes a little-endian CPU");

inline uint8_t clamp_byte(int value) {
  return static_cast<uint8_t>(std::clamp(value, 0, 255));
}

}  // namespace

int video_bytes_per_pixel(VideoPixelFormat format) {
  switch (format) {
    case VideoPixelFormat::kYuyv:
      return 2;
    case VideoPixelFormat::kRgb24:
    case VideoPixelFormat::kBgr24:
      return 3;
    case VideoPixelFormat::kBgrx32:
      return 4;
  }
  return 4;
}

raster::Rgba8 yuv_to_rgb(int y, int u, int v) {
  const int c = kLumaScale * (y - 16) + kRound;
  const int d = u - 128;
  const int e = v - 128;
  return raster::Rgba8{clamp_byte((c + kRedFromV * e) >> 8),
                       clamp_byte((c - kGreenFromU * d - kGreenFromV * e) >> 8),
                       clamp_byte((c + kBlueFromU * d) >> 8), 255};
}

void yuyv_to_rgba_row(const uint8_t* __restrict src, uint8_t* __restrict dst, int pixel_pairs) {
  // One iteration per pair on whole 32-bit words (Y0 U Y1 V in, two R G B A texels out), every
  // step a plain int32 operation on independent lanes: GCC vectorises it at -O2 and above with
  // contiguous loads and one interleave of the stores.
  for (int i = 0; i < pixel_pairs; ++i) {
    uint32_t pair = 0;
    std::memcpy(&pair, src + 4 * static_cast<ptrdiff_t>(i), 4);
    const int c0 = kLumaScale * (static_cast<int>(pair & 0xFF) - 16) + kRound;
    const int d = static_cast<int>((pair >> 8) & 0xFF) - 128;
    const int c1 = kLumaScale * (static_cast<int>((pair >> 16) & 0xFF) - 16) + kRound;
    const int e = static_cast<int>(pair >> 24) - 128;
    const int red = kRedFromV * e;
    const int green = -kGreenFromU * d - kGreenFromV * e;
    const int blue = kBlueFromU * d;
    const uint32_t texel0 = static_cast<uint32_t>(std::clamp((c0 + red) >> 8, 0, 255)) |
                            static_cast<uint32_t>(std::clamp((c0 + green) >> 8, 0, 255)) << 8 |
                            static_cast<uint32_t>(std::clamp((c0 + blue) >> 8, 0, 255)) << 16 | 0xFF000000U;
    const uint32_t texel1 = static_cast<uint32_t>(std::clamp((c1 + red) >> 8, 0, 255)) |
                            static_cast<uint32_t>(std::clamp((c1 + green) >> 8, 0, 255)) << 8 |
                            static_cast<uint32_t>(std::clamp((c1 + blue) >> 8, 0, 255)) << 16 | 0xFF000000U;
    // Little-endian words: byte 0 is R, as RGBA8888 stores it.
    std::memcpy(dst + 8 * static_cast<ptrdiff_t>(i), &texel0, 4);
    std::memcpy(dst + 8 * static_cast<ptrdiff_t>(i) + 4, &texel1, 4);
  }
}

namespace {

/// One frame row `y` to RGBA texels at `out` (width × 4 bytes).
void convert_row(const VideoFrame& frame, int y, uint8_t* __restrict out) {
  const size_t width = static_cast<size_t>(frame.width);
  const uint8_t* __restrict in = frame.row(y).data();
  switch (frame.format) {
    case VideoPixelFormat::kYuyv:
      yuyv_to_rgba_row(in, out, frame.width / 2);
      break;
    case VideoPixelFormat::kRgb24:
      for (size_t x = 0; x < width; ++x) {
        out[4 * x] = in[3 * x];
        out[4 * x + 1] = in[3 * x + 1];
        out[4 * x + 2] = in[3 * x + 2];
        out[4 * x + 3] = 255;
      }
      break;
    case VideoPixelFormat::kBgr24:
      for (size_t x = 0; x < width; ++x) {
        out[4 * x] = in[3 * x + 2];
        out[4 * x + 1] = in[3 * x + 1];
        out[4 * x + 2] = in[3 * x];
        out[4 * x + 3] = 255;
      }
      break;
    case VideoPixelFormat::kBgrx32:
      for (size_t x = 0; x < width; ++x) {
        out[4 * x] = in[4 * x + 2];
        out[4 * x + 1] = in[4 * x + 1];
        out[4 * x + 2] = in[4 * x];
        out[4 * x + 3] = 255;
      }
      break;
  }
}

void convert_frame(const VideoFrame& frame, std::span<raster::Rgba8> dst, bool bottom_up) {
  const size_t width = static_cast<size_t>(frame.width);
  if (frame.empty() || dst.size() < width * static_cast<size_t>(frame.height)) return;
  for (int y = 0; y < frame.height; ++y) {
    const int dst_row = bottom_up ? frame.height - 1 - y : y;
    convert_row(frame, y, reinterpret_cast<uint8_t*>(dst.data() + static_cast<size_t>(dst_row) * width));
  }
}

}  // namespace

void video_frame_to_rgba(const VideoFrame& frame, std::span<raster::Rgba8> dst) {
  convert_frame(frame, dst, /*bottom_up=*/false);
}

void video_frame_to_rgba_bottom_up(const VideoFrame& frame, std::span<raster::Rgba8> dst) {
  convert_frame(frame, dst, /*bottom_up=*/true);
}

float video_frame_mean_luminance(const VideoFrame& frame, int step) {
  if (frame.empty() || frame.width <= 0 || frame.height <= 0) return 0.0F;
  step = std::max(step, 1);
  // Sums of integer luma: Y − 16 (0..219) for YUYV, 299 R + 587 G + 114 B (0..255000) for RGB.
  uint64_t sum = 0;
  uint64_t count = 0;
  const int bpp = video_bytes_per_pixel(frame.format);
  const ptrdiff_t pixel_step = static_cast<ptrdiff_t>(step) * bpp;
  const int samples_per_row = (frame.width + step - 1) / step;
  // The format is chosen once per row, so each inner loop is a plain strided sum.
  for (int y = 0; y < frame.height; y += step) {
    const uint8_t* row = frame.row(y).data();
    uint64_t row_sum = 0;
    switch (frame.format) {
      case VideoPixelFormat::kYuyv:
        for (int i = 0; i < samples_per_row; ++i) {
          row_sum += static_cast<uint64_t>(std::clamp(row[i * pixel_step] - 16, 0, 219));
        }
        break;
      case VideoPixelFormat::kRgb24:
        for (int i = 0; i < samples_per_row; ++i) {
          const uint8_t* p = row + i * pixel_step;
          row_sum += 299U * p[0] + 587U * p[1] + 114U * p[2];
        }
        break;
      case VideoPixelFormat::kBgr24:
      case VideoPixelFormat::kBgrx32:
        for (int i = 0; i < samples_per_row; ++i) {
          const uint8_t* p = row + i * pixel_step;
          row_sum += 299U * p[2] + 587U * p[1] + 114U * p[0];
        }
        break;
    }
    sum += row_sum;
    count += static_cast<uint64_t>(samples_per_row);
  }
  const double full_scale = frame.format == VideoPixelFormat::kYuyv ? 219.0 : 255000.0;
  return static_cast<float>(static_cast<double>(sum) / (static_cast<double>(count) * full_scale));
}

}  // namespace gazelight::platform
