#include "gazelight/hmd/sync_code.hpp"

#include <cstdlib>

#include "gazelight/platform/display_convert.hpp"

namespace gazelight::hmd {

int sync_code_white_pixels(Eye eye, int row_width) {
  return eye == Eye::kRight ? row_width * 3 / 4 : row_width / 4;
}

void draw_sync_code(const raster::ColorView& frame, Eye eye) {
  if (frame.height <= 0 || frame.width <= 0) return;
  const int y = frame.height - 1;
  const int white = sync_code_white_pixels(eye, frame.width);
  platform::fill_rect(frame, 0, y, white, 1, {255, 255, 255, 255});
  platform::fill_rect(frame, white, y, frame.width - white, 1, {0, 0, 0, 255});
}

std::optional<Eye> read_sync_code(const raster::ColorView& frame, int row) {
  if (frame.height <= 0 || frame.width < 8) return std::nullopt;
  const int y = row < 0 ? frame.height - 1 : row;
  if (y >= frame.height) return std::nullopt;
  const int bpp = raster::bytes_per_pixel(frame.format);
  const auto brightness = [&](int x) {
    const raster::Rgba8 c = raster::load_pixel(frame.format, frame.row(y) + static_cast<ptrdiff_t>(x) * bpp);
    return (c.r + c.g + c.b) / 3;
  };
  int run = 0;
  while (run < frame.width && brightness(run) >= 192) ++run;
  for (int x = run; x < frame.width; ++x) {
    if (brightness(x) > 63) return std::nullopt;
  }
  const int tolerance = frame.width / 20;
  if (std::abs(run - frame.width / 4) <= tolerance) return Eye::kLeft;
  if (std::abs(run - frame.width * 3 / 4) <= tolerance) return Eye::kRight;
  return std::nullopt;
}

}  // namespace gazelight::hmd
