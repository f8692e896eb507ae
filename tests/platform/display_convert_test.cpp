#include <gtest/gtest.h>

#include <cstring>

#include "gazelight/platform/display_convert.hpp"

namespace gazelight::platform {
namespace {

using raster::PixelFormat;

raster::ColorBuffer gradient(int w, int h, PixelFormat format) {
  raster::ColorBuffer buffer(w, h, format);
  const raster::ColorView view = buffer.view();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      raster::store_pixel(format, view.row(y) + x * raster::bytes_per_pixel(format),
                          {static_cast<uint8_t>(x * 37 + y), static_cast<uint8_t>(y * 11 + 3),
                           static_cast<uint8_t>(x ^ y * 7), 255});
    }
  }
  return buffer;
}

struct Conversion {
  PixelFormat from;
  PixelFormat to;
};

class Blit : public ::testing::TestWithParam<Conversion> {};

TEST_P(Blit, EqualsStorePixelOfLoadPixel) {
  raster::ColorBuffer src = gradient(37, 23, GetParam().from);
  raster::ColorBuffer dst(50, 30, GetParam().to);
  dst.clear({1, 2, 3, 255});
  blit(src.view(), dst.view(), 5, 4);
  const int src_bpp = raster::bytes_per_pixel(GetParam().from);
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 50; ++x) {
      const bool inside = x >= 5 && x < 42 && y >= 4 && y < 27;
      raster::Rgba8 expected{1, 2, 3, 255};
      if (inside) {
        uint8_t converted[4];
        raster::store_pixel(GetParam().to, converted,
                            raster::load_pixel(GetParam().from, src.view().row(y - 4) + (x - 5) * src_bpp));
        expected = raster::load_pixel(GetParam().to, converted);
      } else {
        uint8_t background[4];
        raster::store_pixel(GetParam().to, background, expected);
        expected = raster::load_pixel(GetParam().to, background);
      }
      ASSERT_EQ(dst.pixel(x, y), expected) << "at " << x << "," << y;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, Blit,
                         ::testing::Values(Conversion{PixelFormat::kRgba8888, PixelFormat::kXrgb8888},
                                           Conversion{PixelFormat::kRgba8888, PixelFormat::kRgb565},
                                           Conversion{PixelFormat::kXrgb8888, PixelFormat::kRgb565},
                                           Conversion{PixelFormat::kXrgb8888, PixelFormat::kRgba8888},
                                           Conversion{PixelFormat::kRgb565, PixelFormat::kXrgb8888},
                                           Conversion{PixelFormat::kXrgb8888, PixelFormat::kXrgb8888},
                                           Conversion{PixelFormat::kRgba8888, PixelFormat::kRgba8888}));

TEST(BlitConversion, RgbaToXrgbByteOrderAndRgb565Rounding) {
  raster::ColorBuffer src(1, 1, PixelFormat::kRgba8888);
  src.clear({0x12, 0x34, 0x56, 0x00});
  raster::ColorBuffer xrgb(1, 1, PixelFormat::kXrgb8888);
  blit(src.view(), xrgb.view(), 0, 0);
  EXPECT_EQ(xrgb.bytes()[0], 0x56);  // B, G, R, X in memory
  EXPECT_EQ(xrgb.bytes()[1], 0x34);
  EXPECT_EQ(xrgb.bytes()[2], 0x12);
  EXPECT_EQ(xrgb.bytes()[3], 0xFF);
  src.clear({255, 128, 0, 255});
  raster::ColorBuffer rgb565(1, 1, PixelFormat::kRgb565);
  blit(src.view(), rgb565.view(), 0, 0);
  const uint16_t value = static_cast<uint16_t>(rgb565.bytes()[0] | rgb565.bytes()[1] << 8);
  EXPECT_EQ(value >> 11, 31);
  EXPECT_EQ((value >> 5) & 63, 32);  // 128/255*63 = 31.6 rounds to 32
  EXPECT_EQ(value & 31, 0);
}

// The direct XRGB8888 loops (eyes into RGB565 and RGBA8888 displays) against store_pixel for every
// channel value, each channel on its own so that a swapped channel shows.
TEST(BlitConversion, XrgbToRgb565AndRgbaMatchStorePixelForEveryChannelValue) {
  raster::ColorBuffer src(256, 3, PixelFormat::kXrgb8888);
  for (int v = 0; v < 256; ++v) {
    const auto c = static_cast<uint8_t>(v);
    const auto other = static_cast<uint8_t>(255 - v);
    const raster::Rgba8 rows[3] = {{c, other, 0, 255}, {0, c, other, 255}, {other, 0, c, 255}};
    for (int y = 0; y < 3; ++y)
      raster::store_pixel(PixelFormat::kXrgb8888, src.view().row(y) + v * 4, rows[y]);
  }
  for (PixelFormat to : {PixelFormat::kRgb565, PixelFormat::kRgba8888}) {
    raster::ColorBuffer dst(256, 3, to);
    blit(src.view(), dst.view(), 0, 0);
    const int bpp = raster::bytes_per_pixel(to);
    for (int y = 0; y < 3; ++y) {
      for (int x = 0; x < 256; ++x) {
        uint8_t expected[4] = {};
        raster::store_pixel(to, expected, src.pixel(x, y));
        ASSERT_EQ(std::memcmp(dst.view().row(y) + x * bpp, expected, static_cast<size_t>(bpp)), 0)
            << raster::pixel_format_name(to) << " at " << x << "," << y;
      }
    }
  }
}

TEST(BlitConversion, ClipsAtEveryEdge) {
  raster::ColorBuffer src = gradient(10, 10, PixelFormat::kRgba8888);
  raster::ColorBuffer dst(8, 8, PixelFormat::kRgba8888);
  dst.clear({0, 0, 0, 0});
  blit(src.view(), dst.view(), -3, -2);
  EXPECT_EQ(dst.pixel(0, 0), src.pixel(3, 2));
  EXPECT_EQ(dst.pixel(6, 7), src.pixel(9, 9));
  EXPECT_EQ(dst.pixel(7, 0), (raster::Rgba8{0, 0, 0, 0}));  // src column 10 does not exist
  blit(src.view(), dst.view(), 20, 20);                     // entirely outside: nothing, no crash
  fill_rect(dst.view(), 6, -4, 10, 6, {9, 9, 9, 9});
  EXPECT_EQ(dst.pixel(7, 1), (raster::Rgba8{9, 9, 9, 9}));
  EXPECT_NE(dst.pixel(5, 1), (raster::Rgba8{9, 9, 9, 9}));
  EXPECT_NE(dst.pixel(7, 2), (raster::Rgba8{9, 9, 9, 9}));
}

}  // namespace
}  // namespace gazelight::platform
