// Render targets: pixel formats and their byte layouts, blending, clears, viewport and scissor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "raster_test_support.hpp"

namespace gazelight::raster::testing {
namespace {

TEST(PixelFormat, NamesRoundTrip) {
  for (PixelFormat f : {PixelFormat::kRgba8888, PixelFormat::kXrgb8888, PixelFormat::kRgb565}) {
    EXPECT_EQ(parse_pixel_format(pixel_format_name(f)), f);
  }
  EXPECT_EQ(parse_pixel_format("rgba8888"), PixelFormat::kRgba8888);
  EXPECT_EQ(parse_pixel_format("xrgb8888"), PixelFormat::kXrgb8888);
  EXPECT_EQ(parse_pixel_format("rgb565"), PixelFormat::kRgb565);
  EXPECT_FALSE(parse_pixel_format("").has_value());
  EXPECT_FALSE(parse_pixel_format("rgb888").has_value());
  EXPECT_FALSE(parse_pixel_format("rgb5651").has_value());
  EXPECT_EQ(bytes_per_pixel(PixelFormat::kRgb565), 2);
  EXPECT_EQ(bytes_per_pixel(PixelFormat::kXrgb8888), 4);
}

TEST(PixelFormat, Rgba8888StoresBytesInRgbaOrder) {
  uint8_t bytes[4] = {};
  store_pixel(PixelFormat::kRgba8888, bytes, Rgba8{1, 2, 3, 4});
  EXPECT_EQ(bytes[0], 1);
  EXPECT_EQ(bytes[1], 2);
  EXPECT_EQ(bytes[2], 3);
  EXPECT_EQ(bytes[3], 4);
  EXPECT_EQ(load_pixel(PixelFormat::kRgba8888, bytes), (Rgba8{1, 2, 3, 4}));
}

TEST(PixelFormat, Xrgb8888StoresBgrAndOpaqueX) {
  uint8_t bytes[4] = {};
  store_pixel(PixelFormat::kXrgb8888, bytes, Rgba8{0x11, 0x22, 0x33, 0x44});
  EXPECT_EQ(bytes[0], 0x33) << "B";
  EXPECT_EQ(bytes[1], 0x22) << "G";
  EXPECT_EQ(bytes[2], 0x11) << "R";
  EXPECT_EQ(bytes[3], 0xFF) << "X";
  EXPECT_EQ(load_pixel(PixelFormat::kXrgb8888, bytes), (Rgba8{0x11, 0x22, 0x33, 255}));
}

int nearest_level(int value, int max_level) {
  return static_cast<int>(std::lround(value * max_level / 255.0));
}

TEST(PixelFormat, Rgb565IsLittleEndianAndRoundsToNearest) {
  uint8_t bytes[2] = {};
  store_pixel(PixelFormat::kRgb565, bytes, Rgba8{255, 0, 0, 7});
  EXPECT_EQ(bytes[0] | (bytes[1] << 8), 0xF800);
  store_pixel(PixelFormat::kRgb565, bytes, Rgba8{0, 255, 0, 7});
  EXPECT_EQ(bytes[0] | (bytes[1] << 8), 0x07E0);
  store_pixel(PixelFormat::kRgb565, bytes, Rgba8{0, 0, 255, 7});
  EXPECT_EQ(bytes[0] | (bytes[1] << 8), 0x001F);
  for (int v = 0; v < 256; ++v) {
    const auto c = static_cast<uint8_t>(v);
    store_pixel(PixelFormat::kRgb565, bytes, Rgba8{c, c, c, 0});
    const int packed = bytes[0] | (bytes[1] << 8);
    ASSERT_EQ(packed >> 11, nearest_level(v, 31)) << "red " << v;
    ASSERT_EQ((packed >> 5) & 63, nearest_level(v, 63)) << "green " << v;
    ASSERT_EQ(packed & 31, nearest_level(v, 31)) << "blue " << v;
  }
}

TEST(PixelFormat, Rgb565LoadsByBitReplication) {
  for (int level = 0; level < 64; ++level) {
    const int r5 = level & 31;
    const int packed = (r5 << 11) | (level << 5) | (31 - r5);
    const uint8_t bytes[2] = {static_cast<uint8_t>(packed & 0xFF), static_cast<uint8_t>(packed >> 8)};
    const Rgba8 p = load_pixel(PixelFormat::kRgb565, bytes);
    EXPECT_EQ(p.r, (r5 << 3) | (r5 >> 2));
    EXPECT_EQ(p.g, (level << 2) | (level >> 4));
    EXPECT_EQ(p.b, ((31 - r5) << 3) | ((31 - r5) >> 2));
    EXPECT_EQ(p.a, 255);
  }
}

TEST(ColorBuffer, ClearAndPixelInEveryFormat) {
  for (PixelFormat f : {PixelFormat::kRgba8888, PixelFormat::kXrgb8888, PixelFormat::kRgb565}) {
    ColorBuffer buffer(5, 3, f);
    EXPECT_EQ(buffer.width(), 5);
    EXPECT_EQ(buffer.height(), 3);
    EXPECT_EQ(buffer.bytes().size(), static_cast<size_t>(5 * 3 * bytes_per_pixel(f)));
    buffer.clear(Rgba8{255, 0, 255, 9});
    const Rgba8 p = buffer.pixel(4, 2);
    EXPECT_EQ(p.r, 255);
    EXPECT_EQ(p.g, 0);
    EXPECT_EQ(p.b, 255);
    EXPECT_EQ(p.a, f == PixelFormat::kRgba8888 ? 9 : 255);
    const ColorView view = buffer.view();
    EXPECT_EQ(view.stride_bytes, 5 * bytes_per_pixel(f));
    EXPECT_EQ(view.format, f);
  }
}

// Draws a triangle covering the target in each format and checks the raw bytes.
TEST(RenderTarget, DrawWritesEachFormatsByteLayout) {
  constexpr int kSize = 8;
  const glm::vec4 c{1.0f, 0.5f, 0.25f, 0.5f};  // 255, 128, 64, 128
  const std::vector<ClipVertex> tri = {window_vertex(0, 0, kSize, kSize, c),
                                       window_vertex(16, 0, kSize, kSize, c),
                                       window_vertex(0, 16, kSize, kSize, c)};
  for (PixelFormat f : {PixelFormat::kRgba8888, PixelFormat::kXrgb8888, PixelFormat::kRgb565}) {
    Canvas canvas(kSize, kSize, f, false, /*row_padding_bytes=*/12);
    draw_triangles(plain_state(kSize, kSize), tri, canvas.target());
    const uint8_t* b = canvas.pixel_bytes(3, 4);
    switch (f) {
      case PixelFormat::kRgba8888:
        EXPECT_EQ(b[0], 255);
        EXPECT_NEAR(b[1], 128, 1);
        EXPECT_NEAR(b[2], 64, 1);
        EXPECT_NEAR(b[3], 128, 1);
        break;
      case PixelFormat::kXrgb8888:
        EXPECT_NEAR(b[0], 64, 1);
        EXPECT_NEAR(b[1], 128, 1);
        EXPECT_EQ(b[2], 255);
        EXPECT_EQ(b[3], 0xFF);
        break;
      case PixelFormat::kRgb565: {
        const int packed = b[0] | (b[1] << 8);
        EXPECT_EQ(packed >> 11, 31);
        EXPECT_NEAR((packed >> 5) & 63, 32, 1);
        EXPECT_NEAR(packed & 31, 8, 1);
        break;
      }
    }
    EXPECT_TRUE(canvas.guards_intact()) << "row padding must not be written";
  }
}

TEST(RenderTarget, ClearColorFillsOnlyTheRect) {
  for (PixelFormat f : {PixelFormat::kRgba8888, PixelFormat::kXrgb8888, PixelFormat::kRgb565}) {
    Canvas canvas(20, 10, f, true, 8);
    clear_color(canvas.target(), Rgba8{0, 0, 255, 255});
    EXPECT_EQ(canvas.count_pixels_not(Rgba8{0, 0, 255, 255}), 0);
    const PixelRect rect{15, 2, 10, 3};  // reaches past the right edge: clipped to the target
    clear_color(canvas.target(), Rgba8{255, 255, 0, 255}, &rect);
    for (int y = 0; y < 10; ++y) {
      for (int x = 0; x < 20; ++x) {
        const bool inside = x >= 15 && y >= 2 && y < 5;
        const Rgba8 p = canvas.pixel(x, y);
        EXPECT_EQ(p.r, inside ? 255 : 0) << x << "," << y;
        EXPECT_EQ(p.b, inside ? 0 : 255) << x << "," << y;
      }
    }
    EXPECT_TRUE(canvas.guards_intact());
    const PixelRect outside{-50, -50, 10, 10};
    clear_color(canvas.target(), Rgba8{1, 1, 1, 1}, &outside);
    clear_depth(canvas.target(), 0.0, &outside);
    EXPECT_TRUE(canvas.guards_intact());
  }
}

struct BlendCase {
  BlendMode mode;
  double expected[4];
};

// Destination (40, 80, 200, 255), source (0.8, 0.4, 0.2, 0.25).
TEST(Blend, ModesFollowGlBlendFunc) {
  constexpr int kSize = 8;
  const double src[4] = {0.8, 0.4, 0.2, 0.25};
  const double dst[4] = {40 / 255.0, 80 / 255.0, 200 / 255.0, 1.0};
  const BlendCase cases[] = {
      {BlendMode::kOff, {src[0], src[1], src[2], src[3]}},
      {BlendMode::kAlpha,
       {src[0] * src[3] + dst[0] * (1 - src[3]), src[1] * src[3] + dst[1] * (1 - src[3]),
        src[2] * src[3] + dst[2] * (1 - src[3]), src[3] * src[3] + dst[3] * (1 - src[3])}},
      {BlendMode::kAdditive,
       {std::min(1.0, src[0] + dst[0]), std::min(1.0, src[1] + dst[1]), std::min(1.0, src[2] + dst[2]),
        std::min(1.0, src[3] + dst[3])}},
  };
  const glm::vec4 c{0.8f, 0.4f, 0.2f, 0.25f};
  const std::vector<ClipVertex> tri = {window_vertex(0, 0, kSize, kSize, c),
                                       window_vertex(16, 0, kSize, kSize, c),
                                       window_vertex(0, 16, kSize, kSize, c)};
  for (const BlendCase& bc : cases) {
    Canvas canvas(kSize, kSize);
    clear_color(canvas.target(), Rgba8{40, 80, 200, 255});
    RenderState state = plain_state(kSize, kSize);
    state.blend = bc.mode;
    draw_triangles(state, tri, canvas.target());
    const Rgba8 p = canvas.pixel(2, 3);
    const int got[4] = {p.r, p.g, p.b, p.a};
    for (int ch = 0; ch < 4; ++ch) {
      EXPECT_NEAR(got[ch], bc.expected[ch] * 255.0, 1.0)
          << "blend " << static_cast<int>(bc.mode) << " channel " << ch;
    }
  }
}

TEST(Blend, AlphaBlendingIntoFormatsWithoutAlphaUsesSourceAlpha) {
  constexpr int kSize = 8;
  const glm::vec4 c{1.0f, 1.0f, 1.0f, 0.5f};
  const std::vector<ClipVertex> tri = {window_vertex(0, 0, kSize, kSize, c),
                                       window_vertex(16, 0, kSize, kSize, c),
                                       window_vertex(0, 16, kSize, kSize, c)};
  for (PixelFormat f : {PixelFormat::kXrgb8888, PixelFormat::kRgb565}) {
    Canvas canvas(kSize, kSize, f);
    clear_color(canvas.target(), Rgba8{0, 0, 0, 255});
    RenderState state = plain_state(kSize, kSize);
    state.blend = BlendMode::kAlpha;
    draw_triangles(state, tri, canvas.target());
    EXPECT_NEAR(canvas.pixel(1, 1).r, 128, f == PixelFormat::kRgb565 ? 5 : 1);
  }
}

// Two eyes side by side in one target: each eye's viewport and scissor keep its pixels on its half,
// even for geometry reaching far outside NDC (inside the guard band).
TEST(ViewportScissor, TwoEyesSideBySideNeverBleed) {
  constexpr int kEye = 48;
  Canvas canvas(2 * kEye, kEye + 8, PixelFormat::kXrgb8888);  // 8 unused rows below
  clear_color(canvas.target(), Rgba8{0, 0, 0, 255});
  // A triangle reaching NDC ±6: covers the whole viewport and far beyond it.
  const auto huge = [](glm::vec4 color) {
    std::vector<ClipVertex> tri(3);
    tri[0].clip = {-6, -6, 0, 1};
    tri[1].clip = {6, -6, 0, 1};
    tri[2].clip = {0, 6, 0, 1};
    for (ClipVertex& v : tri) {
      v.color = color;
    }
    return tri;
  };
  for (int eye = 0; eye < 2; ++eye) {
    RenderState state = plain_state(kEye, kEye);
    state.viewport = PixelRect{eye * kEye, 0, kEye, kEye};
    state.scissor_enabled = eye == 1;  // the viewport alone must already bound the writes
    state.scissor = state.viewport;
    draw_triangles(state, huge(eye == 0 ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 1, 0, 1)), canvas.target());
  }
  for (int y = 0; y < kEye + 8; ++y) {
    for (int x = 0; x < 2 * kEye; ++x) {
      const Rgba8 p = canvas.pixel(x, y);
      const Rgba8 expected = y >= kEye  ? Rgba8{0, 0, 0, 255}
                             : x < kEye ? Rgba8{255, 0, 0, 255}
                                        : Rgba8{0, 255, 0, 255};
      ASSERT_EQ(p, expected) << "pixel " << x << "," << y;
    }
  }
  EXPECT_TRUE(canvas.guards_intact());
}

TEST(ViewportScissor, ScissorInsideTheViewportCutsExactly) {
  constexpr int kSize = 32;
  Canvas canvas(kSize, kSize);
  RenderState state = plain_state(kSize, kSize);
  state.scissor_enabled = true;
  state.scissor = PixelRect{5, 7, 11, 13};
  const glm::vec4 c{1, 1, 1, 1};
  const std::vector<ClipVertex> quad = {
      window_vertex(0, 0, kSize, kSize, c),   window_vertex(32, 0, kSize, kSize, c),
      window_vertex(32, 32, kSize, kSize, c), window_vertex(0, 0, kSize, kSize, c),
      window_vertex(32, 32, kSize, kSize, c), window_vertex(0, 32, kSize, kSize, c)};
  DrawStats stats;
  draw_triangles(state, quad, canvas.target(), &stats);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const bool inside = x >= 5 && x < 16 && y >= 7 && y < 20;
      EXPECT_EQ(canvas.pixel(x, y).r, inside ? 255 : 0) << x << "," << y;
    }
  }
  EXPECT_EQ(stats.fragments_written, 11u * 13u);
  // A scissor reaching outside the target is cut to it.
  state.scissor = PixelRect{-10, 20, 100, 100};
  canvas.clear();
  draw_triangles(state, quad, canvas.target());
  EXPECT_EQ(canvas.count_pixels_not(Rgba8{0, 0, 0, 0}), kSize * 12);
  EXPECT_TRUE(canvas.guards_intact());
}

// NDC (−1, +1) is the top-left corner of the viewport rectangle, wherever it lies in the target.
TEST(ViewportScissor, NdcTopLeftMapsToTheViewportsTopLeftCorner) {
  Canvas canvas(40, 30);
  RenderState state = plain_state(40, 30);
  state.viewport = PixelRect{10, 6, 20, 16};
  // A right triangle with 1.5-pixel legs in the top-left NDC corner: it holds only centre (10.5, 6.5).
  std::vector<ClipVertex> tri(3);
  const float px = 1.5f * 2.0f / 20.0f;
  const float py = 1.5f * 2.0f / 16.0f;
  tri[0].clip = {-1.0f, 1.0f, 0, 1};
  tri[1].clip = {-1.0f + px, 1.0f, 0, 1};
  tri[2].clip = {-1.0f, 1.0f - py, 0, 1};
  draw_triangles(state, tri, canvas.target());
  EXPECT_EQ(canvas.pixel(10, 6), (Rgba8{255, 255, 255, 255})) << "centre (10.5, 6.5) is inside";
  EXPECT_EQ(canvas.count_pixels_not(Rgba8{0, 0, 0, 0}), 1);
}

}  // namespace
}  // namespace gazelight::raster::testing
