// The strip a figure's panels are written side by side into (RGBA, left to right), shared by
// `gazelight figure 3|5|6` and `figure lod`.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/platform/image_io.hpp"

namespace gazelight::apps {

class FigureStrip {
 public:
  FigureStrip(int panel_width, int panel_height, int panels)
      : panel_width_(panel_width),
        height_(panel_height),
        width_(panel_width * panels),
        rgba_(static_cast<size_t>(width_) * static_cast<size_t>(panel_height) * 4) {}

  /// Copies panel `panel`'s RGBA pixels (panel_width × panel_height) into its place.
  void put(int panel, const std::vector<uint8_t>& rgba) {
    const auto row_bytes = static_cast<std::ptrdiff_t>(panel_width_) * 4;
    for (int y = 0; y < height_; ++y) {
      std::copy_n(rgba.begin() + y * row_bytes, row_bytes,
                  rgba_.begin() + (static_cast<std::ptrdiff_t>(y) * width_ +
                                   static_cast<std::ptrdiff_t>(panel) * panel_width_) *
                                      4);
    }
  }

  Status write(const std::string& path) const { return platform::write_png(path, width_, height_, rgba_); }

 private:
  int panel_width_;
  int height_;
  int width_;
  std::vector<uint8_t> rgba_;
};

}  // namespace gazelight::apps
