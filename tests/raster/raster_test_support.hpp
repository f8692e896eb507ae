// Shared helpers of the rasterizer tests: canvases with guard memory, vertices placed in pixel
// coordinates, coverage counting by additive blending, and small geometry utilities.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gazelight/raster/vertex.hpp"

namespace gazelight::raster::testing {

/// A colour buffer and a depth buffer surrounded by guard memory filled with a known pattern, so a
/// test can prove that a draw call wrote nothing outside the target (without relying on ASan).
/// Rows may have padding (stride larger than the width), which must stay untouched as well.
class Canvas {
 public:
  Canvas(int width, int height, PixelFormat format = PixelFormat::kRgba8888, bool with_depth = true,
         int row_padding_bytes = 0);

  int width() const { return width_; }
  int height() const { return height_; }
  PixelFormat format() const { return format_; }

  RenderTarget target();
  ColorView color_view();
  DepthView depth_view();

  Rgba8 pixel(int x, int y) const;
  uint32_t depth(int x, int y) const;
  /// Raw bytes of pixel (x, y) in the target's format.
  const uint8_t* pixel_bytes(int x, int y) const;

  /// Fills colour with `c` and depth with `depth` (the padding and guard memory are not touched).
  void clear(Rgba8 c = {0, 0, 0, 0}, double depth = 1.0);

  /// True when every guard byte and every row-padding byte still holds the guard pattern.
  bool guards_intact() const;

  /// Red channel per pixel, row-major top-down: the coverage count when drawn with coverage_state().
  std::vector<int> red_channel() const;

  /// Pixels (RGB) differing from `c`.
  int count_pixels_not(Rgba8 c) const;

 private:
  static constexpr size_t kGuardBytes = 256;
  static constexpr uint8_t kGuardPattern = 0xA5;

  int width_;
  int height_;
  PixelFormat format_;
  bool with_depth_;
  int stride_bytes_;
  std::vector<uint8_t> color_memory_;
  std::vector<uint32_t> depth_memory_;
};

/// A state covering the whole `width` × `height` target: no culling, no depth, no blending.
RenderState plain_state(int width, int height);

/// plain_state() with additive blending: drawing every triangle with coverage_color() makes the
/// red channel of each pixel count how often it was filled.
RenderState coverage_state(int width, int height);
/// The colour adding one to the red channel per fragment.
glm::vec4 coverage_color();

/// Clip-space position of window point (x, y) (pixels, top-down, pixel centres at i + ½) for a
/// viewport at the origin of size `width` × `height`, with window depth from NDC `z_ndc`, scaled by
/// `w` (so the perspective divide gives the same point back).
glm::vec4 clip_from_window(double x, double y, int width, int height, double z_ndc = 0.0, double w = 1.0);

/// A vertex at window point (x, y) with colour `color`.
ClipVertex window_vertex(double x, double y, int width, int height, glm::vec4 color = glm::vec4(1.0f),
                         double z_ndc = 0.0, double w = 1.0);

/// Window depth for NDC depth `z_ndc` with glDepthRange(near, far) (GL 1.5 section 2.11.1), in double.
double window_depth(double z_ndc, double depth_near = 0.0, double depth_far = 1.0);
/// The stored value of window depth `z` as the tests expect it: z clamped to [0, 1], times 2^30,
/// rounded to nearest.
uint32_t expected_stored_depth(double z);

/// Twice the signed area of the triangle in a y-up frame (positive = counter-clockwise in NDC).
double signed_area_y_up(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c);

/// The value of an 8-bit channel after converting float `c` in [0, 1] (clamped) to the nearest level.
int to_unorm8(double c);

/// Rounds `v` to the 28.8 subpixel grid (1/256 pixel), as snapping does.
double snap_to_subpixel(double v);

/// GL's comparison `fragment FUNC reference`, written out independently of the rasterizer's (the
/// depth and the alpha tests share GL's functions).
template <typename T>
bool gl_compare(DepthFunc func, T fragment, T reference) {
  switch (func) {
    case DepthFunc::kNever:
      return false;
    case DepthFunc::kLess:
      return fragment < reference;
    case DepthFunc::kLequal:
      return fragment <= reference;
    case DepthFunc::kEqual:
      return fragment == reference;
    case DepthFunc::kGreater:
      return fragment > reference;
    case DepthFunc::kGequal:
      return fragment >= reference;
    case DepthFunc::kNotequal:
      return fragment != reference;
    case DepthFunc::kAlways:
      return true;
  }
  return false;
}

/// Renders a map of `values` (one char per pixel) for failure messages, e.g. "..#.." rows.
std::string ascii_map(const std::vector<int>& values, int width, int height);

}  // namespace gazelight::raster::testing
