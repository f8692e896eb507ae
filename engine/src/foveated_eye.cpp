#include "gazelight/engine/foveated_eye.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <glm/trigonometric.hpp>

namespace gazelight::engine {
namespace {

/// Where output coordinate i (a pixel centre) samples the small image: its first tap and the
/// second tap's weight in 1/256, edges clamped.
void bilinear_taps(int out_size, int small_size, std::vector<uint32_t>& first,
                   std::vector<uint16_t>& weight) {
  first.resize(static_cast<size_t>(out_size));
  weight.resize(static_cast<size_t>(out_size));
  const float scale = static_cast<float>(small_size) / static_cast<float>(out_size);
  for (int i = 0; i < out_size; ++i) {
    const float f =
        std::clamp((static_cast<float>(i) + 0.5f) * scale - 0.5f, 0.0f, static_cast<float>(small_size - 1));
    const int i0 = std::min(static_cast<int>(f), small_size - 1);
    first[static_cast<size_t>(i)] = static_cast<uint32_t>(i0);
    weight[static_cast<size_t>(i)] =
        i0 + 1 < small_size ? static_cast<uint16_t>((f - static_cast<float>(i0)) * 256.0f) : uint16_t{0};
  }
}

}  // namespace

Result<FoveationSettings> parse_foveation(const std::string& text) {
  FoveationSettings settings;
  float values[3] = {0.0f, static_cast<float>(settings.periphery_divisor),
                     static_cast<float>(settings.seam_px)};
  size_t start = 0;
  int count = 0;
  while (count < 3) {
    const size_t colon = text.find(':', start);
    const std::string part =
        text.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    char* end = nullptr;
    const float value = std::strtof(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(value)) {
      return Error{"--foveation '" + text + "': expected INSET_DEG[:DIVISOR[:SEAM_PX]], e.g. 20 or 24:4"};
    }
    values[count++] = value;
    if (colon == std::string::npos) break;
    start = colon + 1;
    if (count == 3) return Error{"--foveation '" + text + "': at most three numbers"};
  }
  settings.inset_deg = values[0];
  settings.periphery_divisor = static_cast<int>(values[1]);
  settings.seam_px = static_cast<int>(values[2]);
  if (!(settings.inset_deg > 0.0f && settings.inset_deg < 170.0f)) {
    return Error{"--foveation '" + text + "': the inset must be 0 to 170 degrees"};
  }
  if (values[1] != 2.0f && values[1] != 4.0f) {
    return Error{"--foveation '" + text + "': the periphery divisor must be 2 or 4"};
  }
  if (values[2] != std::floor(values[2]) || settings.seam_px < 0 || settings.seam_px > 32) {
    return Error{"--foveation '" + text + "': the seam must be 0 to 32 pixels"};
  }
  return settings;
}

std::string format_foveation(const FoveationSettings& settings) {
  char text[64];
  std::snprintf(text, sizeof text, "%g:%d:%d", static_cast<double>(settings.inset_deg),
                settings.periphery_divisor, settings.seam_px);
  return text;
}

FoveatedEye::FoveatedEye(const FoveationSettings& settings, int eye_width, int eye_height,
                         raster::ColorBuffer color, raster::DepthBuffer depth)
    : settings_(settings),
      eye_width_(eye_width),
      eye_height_(eye_height),
      periphery_color_(std::move(color)),
      periphery_depth_(std::move(depth)) {
  bilinear_taps(eye_width, periphery_color_.width(), column_first_, column_weight_);
  bilinear_taps(eye_height, periphery_color_.height(), row_first_, row_weight_);
  row_mix_.resize(static_cast<size_t>(periphery_color_.width()) + 1);
}

Result<std::unique_ptr<FoveatedEye>> FoveatedEye::create(int eye_width, int eye_height,
                                                         raster::PixelFormat format,
                                                         const FoveationSettings& settings) {
  if (format != raster::PixelFormat::kRgba8888 && format != raster::PixelFormat::kXrgb8888) {
    return Error{"foveated rendering needs RGBA8888 or XRGB8888 eyes"};
  }
  if (settings.periphery_divisor != 2 && settings.periphery_divisor != 4) {
    return Error{"foveated rendering: the periphery divisor must be 2 or 4"};
  }
  const int d = settings.periphery_divisor;
  const int width = (eye_width + d - 1) / d;
  const int height = (eye_height + d - 1) / d;
  return std::unique_ptr<FoveatedEye>(new FoveatedEye(settings, eye_width, eye_height,
                                                      raster::ColorBuffer(width, height, format),
                                                      raster::DepthBuffer(width, height)));
}

void FoveatedEye::render(FrameLoop& loop, const hmd::Camera& camera, const raster::RenderTarget& target,
                         const raster::PixelRect& viewport, FrameTimings* timings, raster::DrawStats* stats) {
  const glm::mat4 projection = camera.projection_matrix();
  // The inset: camera-space directions within the half angle on each axis, projected to pixels.
  const float t = std::tan(glm::radians(settings_.inset_deg * 0.5f));
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (const float sx : {-1.0f, 1.0f}) {
    for (const float sy : {-1.0f, 1.0f}) {
      const glm::vec4 clip = projection * glm::vec4(sx * t, sy * t, -1.0f, 1.0f);
      const float px = static_cast<float>(viewport.x) +
                       (clip.x / clip.w + 1.0f) * 0.5f * static_cast<float>(viewport.width);
      const float py = static_cast<float>(viewport.y) +
                       (1.0f - clip.y / clip.w) * 0.5f * static_cast<float>(viewport.height);
      x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
    }
  }
  const raster::PixelRect wanted{static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0)),
                                 static_cast<int>(std::ceil(x1) - std::floor(x0)),
                                 static_cast<int>(std::ceil(y1) - std::floor(y0))};
  inset_ = raster::intersect(wanted, viewport);

  // Pass 1: everything, small; levels of detail for the full-resolution image.
  const raster::RenderTarget small{periphery_color_.view(), periphery_depth_.view()};
  const raster::PixelRect small_viewport{0, 0, periphery_color_.width(), periphery_color_.height()};
  EyePass periphery;
  periphery.lod_selection = 1;  // levels for the small image's pixels: coarser than the inset's
  loop.render_eye(camera, small, small_viewport, timings, stats, periphery);
  // Pass 2: the inset at full resolution, as a full render would draw it.
  EyePass inset;
  inset.scissor = &inset_;
  inset.keep_flare_strengths = true;
  inset.draw_within_tan_squared = 2.0f * t * t;  // the inset's corners: √2 · tan(half angle)
  if (inset_.width > 0 && inset_.height > 0) loop.render_eye(camera, target, viewport, timings, stats, inset);
  composite(target.color, viewport);
}

namespace {

constexpr uint32_t kEvenBytes = 0x00FF00FFu;
constexpr uint64_t kLaneBytes = 0x00FF00FF00FF00FFull;

/// a + (b − a)·w/256 on the four bytes of two pixels at once, two bytes per 32-bit half (SWAR).
uint32_t lerp_pixel(uint32_t a, uint32_t b, uint32_t w) {
  const uint32_t a_even = a & kEvenBytes, a_odd = (a >> 8) & kEvenBytes;
  const uint32_t b_even = b & kEvenBytes, b_odd = (b >> 8) & kEvenBytes;
  const uint32_t even = ((a_even * (256 - w) + b_even * w) >> 8) & kEvenBytes;
  const uint32_t odd = (a_odd * (256 - w) + b_odd * w) & ~kEvenBytes;
  return even | odd;
}

uint32_t load_pixel(const uint8_t* p) {
  uint32_t v = 0;
  std::memcpy(&v, p, 4);
  return v;
}

/// The four bytes of a pixel in the four 16-bit lanes of a 64-bit word, so that one multiply
/// weighs all of them (a byte × a weight ≤ 256 stays within its lane).
uint64_t spread_pixel(uint32_t p) {
  uint64_t v = p;
  v = (v | (v << 16)) & 0x0000FFFF0000FFFFull;
  return (v | (v << 8)) & kLaneBytes;
}

uint32_t pack_pixel(uint64_t lanes) {
  lanes = (lanes | (lanes >> 8)) & 0x0000FFFF0000FFFFull;
  return static_cast<uint32_t>(lanes | (lanes >> 16));
}

}  // namespace

void FoveatedEye::composite(const raster::ColorView& eye, const raster::PixelRect& viewport) {
  const uint8_t* small = periphery_color_.bytes().data();
  const int small_width = periphery_color_.width();
  const auto small_stride = static_cast<size_t>(small_width) * 4;
  const size_t small_last_row = static_cast<size_t>(periphery_color_.height()) - 1;
  const int seam = settings_.seam_px;
  const int inset_x0 = inset_.x - viewport.x;
  const int inset_y0 = inset_.y - viewport.y;
  const int inset_x1 = inset_x0 + inset_.width;
  const int inset_y1 = inset_y0 + inset_.height;
  const int width = std::min(viewport.width, eye_width_);
  const int height = std::min(viewport.height, eye_height_);
  uint64_t* mixed = row_mix_.data();
  for (int y = 0; y < height; ++y) {
    uint8_t* row = eye.row(viewport.y + y) + static_cast<size_t>(viewport.x) * 4;
    // The small image's two rows weighed for this output row once, then two taps per pixel.
    const size_t y0 = row_first_[static_cast<size_t>(y)];
    const uint64_t wy = row_weight_[static_cast<size_t>(y)];
    const uint8_t* top = small + y0 * small_stride;
    const uint8_t* bottom = small + std::min(y0 + 1, small_last_row) * small_stride;
    for (int x = 0; x < small_width; ++x) {
      const uint64_t upper = spread_pixel(load_pixel(top + static_cast<size_t>(x) * 4));
      const uint64_t lower = spread_pixel(load_pixel(bottom + static_cast<size_t>(x) * 4));
      mixed[x] = ((upper * (256 - wy) + lower * wy) >> 8) & kLaneBytes;
    }
    mixed[small_width] = mixed[small_width - 1];  // the last column's second tap (weight 0)
    const bool row_in_inset = y >= inset_y0 && y < inset_y1;
    const int dy = row_in_inset ? std::min(y - inset_y0, inset_y1 - 1 - y) : -1;
    for (int x = 0; x < width; ++x) {
      int depth_in = -1;
      if (row_in_inset && x >= inset_x0 && x < inset_x1) {
        depth_in = std::min(dy, std::min(x - inset_x0, inset_x1 - 1 - x));
        if (depth_in >= seam) {
          x = std::max(x, inset_x1 - 1 - seam);  // over the inset's interior
          continue;
        }
      }
      const size_t x0 = column_first_[static_cast<size_t>(x)];
      const uint64_t wx = column_weight_[static_cast<size_t>(x)];
      uint32_t out = pack_pixel(((mixed[x0] * (256 - wx) + mixed[x0 + 1] * wx) >> 8) & kLaneBytes);
      uint8_t* pixel = row + static_cast<size_t>(x) * 4;
      if (depth_in >= 0) {
        // The seam blends from the small image at the inset's border to the inset `seam` pixels in.
        const auto keep = static_cast<uint32_t>((2 * depth_in + 1) * 128 / seam);
        out = lerp_pixel(out, load_pixel(pixel), keep);
      }
      std::memcpy(pixel, &out, 4);
    }
  }
}

}  // namespace gazelight::engine
