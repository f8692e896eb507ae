// Image comparison for tests: statistics, diff images written on failure, golden files.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gazelight/raster/render_target.hpp"

namespace gazelight::test {

struct ImageDifference {
  int width = 0;
  int height = 0;
  /// Pixels whose RGB differ at all.
  int64_t differing_pixels = 0;
  /// Largest per-channel difference (RGB, and alpha when compared).
  int max_channel_difference = 0;
  /// Largest alpha difference (0 unless alpha was compared).
  int max_alpha_difference = 0;
  /// Pixels whose channels all lie within `tolerance` (the argument of compare_rgba()).
  int64_t pixels_within_tolerance = 0;
  /// Peak signal-to-noise ratio over RGB in dB (infinity when identical).
  double psnr_db = 0.0;
  int first_differing_x = -1;
  int first_differing_y = -1;

  double fraction_within_tolerance() const {
    return static_cast<double>(pixels_within_tolerance) / (static_cast<double>(width) * height);
  }
};

/// Compares two RGBA images of the same size: RGB, and alpha too with `with_alpha` (a pixel then
/// differs when any of its four channels does). PSNR is over RGB.
ImageDifference compare_rgba(std::span<const uint8_t> a, std::span<const uint8_t> b, int width, int height,
                             int tolerance = 0, bool with_alpha = false);

/// Writes a PNG showing where two images differ: identical pixels dimmed grey, differing ones red
/// scaled by the difference. Returns the path written.
std::string write_diff_png(const std::string& name, std::span<const uint8_t> a, std::span<const uint8_t> b,
                           int width, int height);

/// Directory for test artefacts (diff images, renders): <build>/test-output, created on demand.
std::string artefact_dir();

/// Reads a ColorBuffer as RGBA bytes, top row first.
std::vector<uint8_t> to_rgba(const raster::ColorBuffer& buffer);

/// Golden image check: compares `rgba` with tests/golden/<name>.png. When the environment variable
/// GAZELIGHT_UPDATE_GOLDEN=1 is set, writes the golden file instead and returns an empty string.
/// Otherwise returns an empty string on an exact match, or a message naming the diff PNG written.
std::string check_golden(const std::string& name, std::span<const uint8_t> rgba, int width, int height);

}  // namespace gazelight::test
