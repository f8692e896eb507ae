// YUYV → RGBA against the BT.601 limited-range formula, exhaustively, and the other frame layouts.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gazelight/platform/video_convert.hpp"

namespace gazelight::platform {
namespace {

/// The documented integer formula, written out independently of the library's code.
int reference_channel(int value) {
  return value < 0 ? 0 : (value > 255 ? 255 : value);
}
raster::Rgba8 reference_rgb(int y, int u, int v) {
  const int c = y - 16;
  const int d = u - 128;
  const int e = v - 128;
  // Floor division by 256 (arithmetic shift), written as a division of non-negative numbers.
  const auto shift = [](int x) { return x >= 0 ? x / 256 : -((-x + 255) / 256); };
  return raster::Rgba8{static_cast<uint8_t>(reference_channel(shift(298 * c + 409 * e + 128))),
                       static_cast<uint8_t>(reference_channel(shift(298 * c - 100 * d - 208 * e + 128))),
                       static_cast<uint8_t>(reference_channel(shift(298 * c + 516 * d + 128))), 255};
}

TEST(YuvToRgb, VectorRowMatchesTheFormulaForEveryYuvTriple) {
  // One row per (U, V): 128 pairs with Y0 = 2k, Y1 = 2k + 1 cover all 256 Y values.
  std::vector<uint8_t> yuyv(256 * 2);
  std::vector<uint8_t> rgba(256 * 4);
  int mismatches = 0;
  for (int u = 0; u < 256; ++u) {
    for (int v = 0; v < 256; ++v) {
      for (int k = 0; k < 128; ++k) {
        yuyv[4 * k] = static_cast<uint8_t>(2 * k);
        yuyv[4 * k + 1] = static_cast<uint8_t>(u);
        yuyv[4 * k + 2] = static_cast<uint8_t>(2 * k + 1);
        yuyv[4 * k + 3] = static_cast<uint8_t>(v);
      }
      yuyv_to_rgba_row(yuyv.data(), rgba.data(), 128);
      for (int y = 0; y < 256; ++y) {
        const raster::Rgba8 want = reference_rgb(y, u, v);
        const uint8_t* got = &rgba[static_cast<size_t>(4 * y)];
        if (got[0] != want.r || got[1] != want.g || got[2] != want.b || got[3] != 255) {
          if (++mismatches <= 5) {
            ADD_FAILURE() << "Y " << y << " U " << u << " V " << v << ": got " << int(got[0]) << ","
                          << int(got[1]) << "," << int(got[2]) << "," << int(got[3]) << " want "
                          << int(want.r) << "," << int(want.g) << "," << int(want.b);
          }
        }
        const raster::Rgba8 scalar = yuv_to_rgb(y, u, v);
        if (scalar.r != want.r || scalar.g != want.g || scalar.b != want.b) ++mismatches;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(YuvToRgb, IntegerFormulaStaysWithinOneOfRealBt601) {
  // The real-valued BT.601 limited-range inverse: R = 255/219 (Y − 16) + 1.402 · 255/224 (V − 128), ...
  double worst = 0.0;
  for (int y = 16; y <= 235; ++y) {
    for (int u = 16; u <= 240; u += 4) {
      for (int v = 16; v <= 240; v += 4) {
        const double c = 255.0 / 219.0 * (y - 16);
        const double k = 255.0 / 224.0;
        const double r = c + 1.402 * k * (v - 128);
        const double g = c - 0.344136 * k * (u - 128) - 0.714136 * k * (v - 128);
        const double b = c + 1.772 * k * (u - 128);
        const raster::Rgba8 got = yuv_to_rgb(y, u, v);
        const auto clamp = [](double x) { return x < 0 ? 0.0 : (x > 255 ? 255.0 : x); };
        worst = std::max(
            {worst, std::abs(got.r - clamp(r)), std::abs(got.g - clamp(g)), std::abs(got.b - clamp(b))});
      }
    }
  }
  EXPECT_LE(worst, 1.5) << "8.8 fixed point should round to within about one step of the real formula";
}

TEST(YuvToRgb, KnownColours) {
  EXPECT_EQ(yuv_to_rgb(16, 128, 128), (raster::Rgba8{0, 0, 0, 255}));         // black
  EXPECT_EQ(yuv_to_rgb(235, 128, 128), (raster::Rgba8{255, 255, 255, 255}));  // white
  const raster::Rgba8 red = yuv_to_rgb(81, 90, 240);                          // BT.601 100 % red
  EXPECT_GE(red.r, 254);
  EXPECT_LE(red.g, 1);
  EXPECT_LE(red.b, 1);
}

VideoFrame frame_of(VideoPixelFormat format, int width, int height, std::vector<uint8_t> bytes, int stride) {
  VideoFrame frame;
  frame.format = format;
  frame.width = width;
  frame.height = height;
  frame.stride = stride;
  frame.bytes = std::move(bytes);
  frame.index = 1;
  return frame;
}

TEST(VideoFrameToRgba, ConvertsEveryLayoutHonouringTheStride) {
  // 2x2 frames with one padding byte per row.
  const VideoFrame rgb =
      frame_of(VideoPixelFormat::kRgb24, 2, 2, {1, 2, 3, 4, 5, 6, 0, 7, 8, 9, 10, 11, 12, 0}, 7);
  const VideoFrame bgr =
      frame_of(VideoPixelFormat::kBgr24, 2, 2, {3, 2, 1, 6, 5, 4, 0, 9, 8, 7, 12, 11, 10, 0}, 7);
  const VideoFrame bgrx =
      frame_of(VideoPixelFormat::kBgrx32, 2, 2, {3, 2, 1, 0, 6, 5, 4, 0, 0, 9, 8, 7, 0, 12, 11, 10, 0, 0}, 9);
  for (const VideoFrame* frame : {&rgb, &bgr, &bgrx}) {
    std::vector<raster::Rgba8> out(4);
    video_frame_to_rgba(*frame, out);
    EXPECT_EQ(out[0], (raster::Rgba8{1, 2, 3, 255}));
    EXPECT_EQ(out[1], (raster::Rgba8{4, 5, 6, 255}));
    EXPECT_EQ(out[2], (raster::Rgba8{7, 8, 9, 255}));
    EXPECT_EQ(out[3], (raster::Rgba8{10, 11, 12, 255}));
  }
  const VideoFrame yuyv = frame_of(VideoPixelFormat::kYuyv, 2, 1, {16, 128, 235, 128}, 4);
  std::vector<raster::Rgba8> out(2);
  video_frame_to_rgba(yuyv, out);
  EXPECT_EQ(out[0], (raster::Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(out[1], (raster::Rgba8{255, 255, 255, 255}));
}

TEST(VideoFrameToRgba, TooSmallADestinationIsLeftAlone) {
  const VideoFrame yuyv = frame_of(VideoPixelFormat::kYuyv, 2, 1, {16, 128, 235, 128}, 4);
  std::vector<raster::Rgba8> out(1, raster::Rgba8{9, 9, 9, 9});
  video_frame_to_rgba(yuyv, out);
  EXPECT_EQ(out[0], (raster::Rgba8{9, 9, 9, 9}));
}

TEST(VideoFrameMeanLuminance, BlackWhiteAndGrey) {
  std::vector<uint8_t> black(8 * 8 * 2);
  std::vector<uint8_t> white(8 * 8 * 2);
  for (size_t i = 0; i < black.size(); i += 2) {
    black[i] = 16;
    black[i + 1] = 128;
    white[i] = 235;
    white[i + 1] = 128;
  }
  EXPECT_FLOAT_EQ(video_frame_mean_luminance(frame_of(VideoPixelFormat::kYuyv, 8, 8, black, 16), 1), 0.0F);
  EXPECT_FLOAT_EQ(video_frame_mean_luminance(frame_of(VideoPixelFormat::kYuyv, 8, 8, white, 16), 1), 1.0F);
  // Half the rows white: mean 0.5 with every row sampled.
  std::vector<uint8_t> half = black;
  std::copy(white.begin(), white.begin() + 4 * 16, half.begin());
  EXPECT_FLOAT_EQ(video_frame_mean_luminance(frame_of(VideoPixelFormat::kYuyv, 8, 8, half, 16), 1), 0.5F);
  const VideoFrame grey = frame_of(VideoPixelFormat::kRgb24, 1, 1, {51, 51, 51}, 3);
  EXPECT_NEAR(video_frame_mean_luminance(grey), 0.2F, 1e-6F);
  EXPECT_EQ(video_frame_mean_luminance(VideoFrame{}), 0.0F);
}

}  // namespace
}  // namespace gazelight::platform
