#include <gtest/gtest.h>

#include "gazelight/hmd/sync_code.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::hmd {
namespace {

using raster::PixelFormat;

class SyncCode : public ::testing::TestWithParam<PixelFormat> {};

TEST_P(SyncCode, DrawnCodeReadsBackAsTheSameEye) {
  raster::ColorBuffer frame(800, 600, GetParam());
  frame.clear({90, 140, 200, 255});
  const raster::Rgba8 background = frame.pixel(10, 598);  // as stored in this format
  for (Eye eye : {Eye::kLeft, Eye::kRight}) {
    draw_sync_code(frame.view(), eye);
    EXPECT_EQ(read_sync_code(frame.view()), eye);
    // Only the bottom row changes.
    EXPECT_EQ(frame.pixel(10, 598), background) << "row above the code";
  }
  draw_sync_code(frame.view(), Eye::kLeft);
  EXPECT_EQ(frame.pixel(199, 599).r, 255);
  EXPECT_EQ(frame.pixel(200, 599).r, 0);
  draw_sync_code(frame.view(), Eye::kRight);
  EXPECT_EQ(frame.pixel(599, 599).g, 255);
  EXPECT_EQ(frame.pixel(600, 599).g, 0);
}

INSTANTIATE_TEST_SUITE_P(Formats, SyncCode,
                         ::testing::Values(PixelFormat::kRgba8888, PixelFormat::kXrgb8888,
                                           PixelFormat::kRgb565));

TEST(SyncCodeRead, RejectsRowsThatAreNotACode) {
  raster::ColorBuffer frame(640, 4, PixelFormat::kRgba8888);
  frame.clear({0, 0, 0, 255});
  EXPECT_FALSE(read_sync_code(frame.view()).has_value());  // all black
  frame.clear({255, 255, 255, 255});
  EXPECT_FALSE(read_sync_code(frame.view()).has_value());  // all white
  frame.clear({128, 128, 128, 255});
  EXPECT_FALSE(read_sync_code(frame.view()).has_value());  // grey scene content
  frame.clear({0, 0, 0, 255});
  draw_sync_code(frame.view(), Eye::kLeft);
  const raster::ColorView view = frame.view();
  // A white speck to the right of the run is not a code.
  raster::store_pixel(view.format, view.row(3) + 500 * 4, {255, 255, 255, 255});
  EXPECT_FALSE(read_sync_code(view).has_value());
  // A run of half the row is neither eye.
  frame.clear({0, 0, 0, 255});
  for (int x = 0; x < 320; ++x) raster::store_pixel(view.format, view.row(3) + x * 4, {255, 255, 255, 255});
  EXPECT_FALSE(read_sync_code(view).has_value());
}

TEST(SyncCodeRead, ExplicitRowAndWidths) {
  EXPECT_EQ(sync_code_white_pixels(Eye::kLeft, 800), 200);
  EXPECT_EQ(sync_code_white_pixels(Eye::kRight, 800), 600);
  raster::ColorBuffer frame(800, 10, PixelFormat::kXrgb8888);
  raster::ColorView top = frame.view();
  top.height = 4;
  draw_sync_code(top, Eye::kRight);  // row 3
  EXPECT_EQ(read_sync_code(frame.view(), 3), Eye::kRight);
  EXPECT_FALSE(read_sync_code(frame.view()).has_value());  // bottom row untouched (black)
}

}  // namespace
}  // namespace gazelight::hmd
