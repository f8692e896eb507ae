#include "raster_test_support.hpp"

#include <algorithm>
#include <cmath>

namespace gazelight::raster::testing {

Canvas::Canvas(int width, int height, PixelFormat format, bool with_depth, int row_padding_bytes)
    : width_(width),
      height_(height),
      format_(format),
      with_depth_(with_depth),
      stride_bytes_(width * bytes_per_pixel(format) + row_padding_bytes),
      color_memory_(kGuardBytes * 2 + static_cast<size_t>(stride_bytes_) * height, kGuardPattern),
      depth_memory_(with_depth ? kGuardBytes * 2 + static_cast<size_t>(width) * height : 0, 0xA5A5A5A5u) {
  clear();
}

ColorView Canvas::color_view() {
  ColorView view;
  view.pixels = color_memory_.data() + kGuardBytes;
  view.width = width_;
  view.height = height_;
  view.stride_bytes = stride_bytes_;
  view.format = format_;
  return view;
}

DepthView Canvas::depth_view() {
  DepthView view;
  if (with_depth_) {
    view.values = depth_memory_.data() + kGuardBytes;
    view.width = width_;
    view.height = height_;
    view.stride = width_;
  }
  return view;
}

RenderTarget Canvas::target() {
  return RenderTarget{color_view(), depth_view()};
}

const uint8_t* Canvas::pixel_bytes(int x, int y) const {
  return color_memory_.data() + kGuardBytes + static_cast<size_t>(y) * stride_bytes_ +
         static_cast<size_t>(x) * bytes_per_pixel(format_);
}

// Decoded here rather than with load_pixel() so the tests do not trust the code they check.
Rgba8 Canvas::pixel(int x, int y) const {
  const uint8_t* p = pixel_bytes(x, y);
  switch (format_) {
    case PixelFormat::kRgba8888:
      return {p[0], p[1], p[2], p[3]};
    case PixelFormat::kXrgb8888:
      return {p[2], p[1], p[0], 255};
    case PixelFormat::kRgb565: {
      const int v = p[0] | (p[1] << 8);
      const int r = (v >> 11) & 31;
      const int g = (v >> 5) & 63;
      const int b = v & 31;
      return {static_cast<uint8_t>((r << 3) | (r >> 2)), static_cast<uint8_t>((g << 2) | (g >> 4)),
              static_cast<uint8_t>((b << 3) | (b >> 2)), 255};
    }
  }
  return {};
}

uint32_t Canvas::depth(int x, int y) const {
  return depth_memory_[kGuardBytes + static_cast<size_t>(y) * width_ + x];
}

void Canvas::clear(Rgba8 c, double depth_value) {
  const int bpp = bytes_per_pixel(format_);
  for (int y = 0; y < height_; ++y) {
    uint8_t* row = color_memory_.data() + kGuardBytes + static_cast<size_t>(y) * stride_bytes_;
    for (int x = 0; x < width_; ++x) {
      uint8_t* p = row + static_cast<size_t>(x) * bpp;
      switch (format_) {
        case PixelFormat::kRgba8888:
          p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a;
          break;
        case PixelFormat::kXrgb8888:
          p[0] = c.b, p[1] = c.g, p[2] = c.r, p[3] = 255;
          break;
        case PixelFormat::kRgb565: {
          const int v =
              ((c.r * 31 + 127) / 255) << 11 | ((c.g * 63 + 127) / 255) << 5 | ((c.b * 31 + 127) / 255);
          p[0] = static_cast<uint8_t>(v & 0xFF);
          p[1] = static_cast<uint8_t>(v >> 8);
          break;
        }
      }
    }
  }
  if (with_depth_) {
    const uint32_t d = expected_stored_depth(depth_value);
    std::fill(depth_memory_.begin() + kGuardBytes, depth_memory_.end() - kGuardBytes, d);
  }
}

bool Canvas::guards_intact() const {
  for (size_t i = 0; i < kGuardBytes; ++i) {
    if (color_memory_[i] != kGuardPattern || color_memory_[color_memory_.size() - 1 - i] != kGuardPattern) {
      return false;
    }
  }
  const size_t row_bytes = static_cast<size_t>(width_) * bytes_per_pixel(format_);
  for (int y = 0; y < height_; ++y) {
    const uint8_t* row = color_memory_.data() + kGuardBytes + static_cast<size_t>(y) * stride_bytes_;
    for (size_t i = row_bytes; i < static_cast<size_t>(stride_bytes_); ++i) {
      if (row[i] != kGuardPattern) {
        return false;
      }
    }
  }
  if (with_depth_) {
    for (size_t i = 0; i < kGuardBytes; ++i) {
      if (depth_memory_[i] != 0xA5A5A5A5u || depth_memory_[depth_memory_.size() - 1 - i] != 0xA5A5A5A5u) {
        return false;
      }
    }
  }
  return true;
}

std::vector<int> Canvas::red_channel() const {
  std::vector<int> out(static_cast<size_t>(width_) * height_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      out[static_cast<size_t>(y) * width_ + x] = pixel(x, y).r;
    }
  }
  return out;
}

int Canvas::count_pixels_not(Rgba8 c) const {
  int n = 0;
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const Rgba8 p = pixel(x, y);
      n += (p.r != c.r || p.g != c.g || p.b != c.b) ? 1 : 0;
    }
  }
  return n;
}

RenderState plain_state(int width, int height) {
  RenderState state;
  state.viewport = PixelRect{0, 0, width, height};
  state.cull = CullMode::kNone;
  state.depth_test = false;
  state.depth_write = false;
  state.blend = BlendMode::kOff;
  return state;
}

RenderState coverage_state(int width, int height) {
  RenderState state = plain_state(width, height);
  state.blend = BlendMode::kAdditive;
  return state;
}

glm::vec4 coverage_color() {
  return glm::vec4(1.0f / 255.0f, 0.0f, 0.0f, 0.0f);
}

glm::vec4 clip_from_window(double x, double y, int width, int height, double z_ndc, double w) {
  const double ndc_x = 2.0 * x / width - 1.0;
  const double ndc_y = 1.0 - 2.0 * y / height;
  return glm::vec4(static_cast<float>(ndc_x * w), static_cast<float>(ndc_y * w),
                   static_cast<float>(z_ndc * w), static_cast<float>(w));
}

ClipVertex window_vertex(double x, double y, int width, int height, glm::vec4 color, double z_ndc, double w) {
  ClipVertex v;
  v.clip = clip_from_window(x, y, width, height, z_ndc, w);
  v.color = color;
  return v;
}

double window_depth(double z_ndc, double depth_near, double depth_far) {
  return z_ndc * (depth_far - depth_near) / 2.0 + (depth_far + depth_near) / 2.0;
}

uint32_t expected_stored_depth(double z) {
  return static_cast<uint32_t>(std::floor(std::clamp(z, 0.0, 1.0) * 1073741824.0 + 0.5));
}

double signed_area_y_up(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
}

int to_unorm8(double c) {
  return static_cast<int>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
}

double snap_to_subpixel(double v) {
  return std::nearbyint(v * 256.0) / 256.0;
}

std::string ascii_map(const std::vector<int>& values, int width, int height) {
  std::string out;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int v = values[static_cast<size_t>(y) * width + x];
      out += v == 0 ? '.' : (v < 10 ? static_cast<char>('0' + v) : '*');
    }
    out += '\n';
  }
  return out;
}

}  // namespace gazelight::raster::testing
