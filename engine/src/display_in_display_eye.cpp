#include "gazelight/engine/display_in_display_eye.hpp"

#include <cmath>

#include <glm/trigonometric.hpp>

namespace gazelight::engine {

hmd::Camera with_field_of_view(const hmd::Camera& camera, float horizontal_deg, float vertical_deg) {
  hmd::Camera result = camera;
  result.fov_y_deg = vertical_deg;
  // gluPerspective's x scale is cot(fov_y / 2) / aspect.
  result.aspect = std::tan(glm::radians(horizontal_deg) * 0.5f) / std::tan(glm::radians(vertical_deg) * 0.5f);
  return result;
}

void DisplayInDisplayEye::render(FrameLoop& loop, const hmd::Camera& camera,
                                 const raster::RenderTarget& target, const raster::PixelRect& viewport,
                                 FrameTimings* timings, raster::DrawStats* stats) const {
  const int inset_height = viewport.height / 2;
  const raster::PixelRect inset_view{viewport.x, viewport.y, viewport.width, inset_height};
  const raster::PixelRect wide_view{viewport.x, viewport.y + inset_height, viewport.width,
                                    viewport.height - inset_height};
  EyePass inset;
  inset.lod_selection = 0;
  loop.render_eye(with_field_of_view(camera, settings_.inset_horizontal_deg, settings_.inset_vertical_deg),
                  target, inset_view, timings, stats, inset);
  EyePass wide;
  wide.lod_selection = 1;  // its own hysteresis: the same object is smaller in the wide view's pixels
  loop.render_eye(with_field_of_view(camera, settings_.wide_horizontal_deg, settings_.wide_vertical_deg),
                  target, wide_view, timings, stats, wide);
}

}  // namespace gazelight::engine
