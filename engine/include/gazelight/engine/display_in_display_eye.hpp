// One eye of a display-in-display HMD (a wide display with a second display in its centre, as the
// Wide5): two views from the eye's pose rendered at full resolution into the eye's viewport — the
// inset's narrow field in the top half, the wide field in the bottom half. Each view has its own
// level-of-detail selection (sizes in its own pixels) and its own lamp-flare visibility.
#pragma once

#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/hmd/camera.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::engine {

/// Fields of view of the two views, degrees (horizontal, vertical; the wide one the larger on both).
struct DisplayInDisplaySettings {
  float inset_horizontal_deg = 90.0f;
  float inset_vertical_deg = 73.7f;
  float wide_horizontal_deg = 150.0f;
  float wide_vertical_deg = 130.0f;
};

/// `camera` with its lens replaced by a symmetric one of horizontal × vertical degrees (pose, near
/// and far kept).
hmd::Camera with_field_of_view(const hmd::Camera& camera, float horizontal_deg, float vertical_deg);

class DisplayInDisplayEye {
 public:
  explicit DisplayInDisplayEye(const DisplayInDisplaySettings& settings) : settings_(settings) {}

  /// The inset view into the top half of `viewport` (its height ÷ 2, rounded down), the wide view
  /// into the rest, both through `loop` from `camera`'s pose. Allocates nothing.
  void render(FrameLoop& loop, const hmd::Camera& camera, const raster::RenderTarget& target,
              const raster::PixelRect& viewport, FrameTimings* timings = nullptr,
              raster::DrawStats* stats = nullptr) const;

  const DisplayInDisplaySettings& settings() const { return settings_; }

 private:
  DisplayInDisplaySettings settings_;
};

}  // namespace gazelight::engine
