// Display-in-display eyes (engine/display_in_display_eye.hpp): the top half of the eye is exactly a
// render of the inset's field into a view of that size, the bottom half one of the wide field, and
// the two differ (the inset magnifies the centre).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine_test_support.hpp"
#include "gazelight/engine/display_in_display_eye.hpp"

namespace gazelight::engine::test {
namespace {

double half_tan(double deg) {
  return std::tan(deg * std::numbers::pi / 360.0);
}

TEST(DisplayInDisplayEye, FieldOfViewSetsBothAxes) {
  hmd::Camera camera;
  camera.position = glm::vec3(1.0f, 2.0f, 3.0f);
  const hmd::Camera wide = with_field_of_view(camera, 150.0f, 130.0f);
  EXPECT_EQ(wide.position, camera.position);
  const glm::mat4 p = wide.projection_matrix();
  EXPECT_NEAR(1.0 / p[0][0], half_tan(150.0), 1e-4);
  EXPECT_NEAR(1.0 / p[1][1], half_tan(130.0), 1e-4);
}

// Each half against its own render at the same place in a target of the eye's size (separate loops,
// each with fresh level-of-detail history; the same place, since the viewport's offset takes part
// in the float → subpixel conversion of the vertices).
TEST(DisplayInDisplayEye, EachHalfIsItsOwnViewRenderedAlone) {
  for (const char* scene : {"helicopter.json", "city.json"}) {
    auto loop = load_shipped(scene);
    auto inset_loop = load_shipped(scene);
    auto wide_loop = load_shipped(scene);
    ASSERT_TRUE(loop && inset_loop && wide_loop);
    const double t = 3.0;
    for (FrameLoop* l : {loop.get(), inset_loop.get(), wide_loop.get()}) l->update(t);
    const int width = 200;
    const int view_height = 150;
    const hmd::Camera camera = head_camera(loop->head_path().pose(t), loop->scene().camera, 4.0f / 3.0f);
    const DisplayInDisplaySettings settings{60.0f, 46.8f, 140.0f, 120.0f};
    EyeTarget eye(width, 2 * view_height);
    DisplayInDisplayEye(settings).render(*loop, camera, eye.target(), eye.viewport());
    EyeTarget inset(width, view_height);
    EyeTarget wide(width, 2 * view_height);
    const raster::PixelRect lower_half{0, view_height, width, view_height};
    inset_loop->render_eye(
        with_field_of_view(camera, settings.inset_horizontal_deg, settings.inset_vertical_deg),
        inset.target(), inset.viewport());
    wide_loop->render_eye(
        with_field_of_view(camera, settings.wide_horizontal_deg, settings.wide_vertical_deg), wide.target(),
        lower_half);
    long inset_differing = 0, wide_differing = 0, halves_differing = 0, lit = 0;
    for (int y = 0; y < view_height; ++y) {
      for (int x = 0; x < width; ++x) {
        const raster::Rgba8 top = eye.color.pixel(x, y);
        const raster::Rgba8 bottom = eye.color.pixel(x, view_height + y);
        const auto same = [](const raster::Rgba8& a, const raster::Rgba8& b) {
          return a.r == b.r && a.g == b.g && a.b == b.b;
        };
        inset_differing += same(top, inset.color.pixel(x, y)) ? 0 : 1;
        wide_differing += same(bottom, wide.color.pixel(x, view_height + y)) ? 0 : 1;
        halves_differing += same(top, bottom) ? 0 : 1;
        lit += luma(top) > 8.0 ? 1 : 0;
      }
    }
    EXPECT_EQ(inset_differing, 0) << scene;
    EXPECT_EQ(wide_differing, 0) << scene;
    EXPECT_GT(halves_differing, width * view_height / 10) << scene;
    EXPECT_GT(lit, 100) << scene;
  }
}

}  // namespace
}  // namespace gazelight::engine::test
