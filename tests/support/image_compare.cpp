#include "image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "gazelight/platform/image_io.hpp"

namespace gazelight::test {

ImageDifference compare_rgba(std::span<const uint8_t> a, std::span<const uint8_t> b, int width, int height,
                             int tolerance, bool with_alpha) {
  ImageDifference d;
  d.width = width;
  d.height = height;
  double squared_error = 0.0;
  const size_t pixels = static_cast<size_t>(width) * height;
  for (size_t i = 0; i < pixels; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int delta = std::abs(int{a[i * 4 + c]} - int{b[i * 4 + c]});
      worst = std::max(worst, delta);
      squared_error += static_cast<double>(delta) * delta;
    }
    if (with_alpha) {
      const int delta = std::abs(int{a[i * 4 + 3]} - int{b[i * 4 + 3]});
      d.max_alpha_difference = std::max(d.max_alpha_difference, delta);
      worst = std::max(worst, delta);
    }
    if (worst > 0) {
      if (d.differing_pixels == 0) {
        d.first_differing_x = static_cast<int>(i % width);
        d.first_differing_y = static_cast<int>(i / width);
      }
      ++d.differing_pixels;
    }
    if (worst <= tolerance) {
      ++d.pixels_within_tolerance;
    }
    d.max_channel_difference = std::max(d.max_channel_difference, worst);
  }
  const double mse = squared_error / (static_cast<double>(pixels) * 3.0);
  d.psnr_db = mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
  return d;
}

std::string artefact_dir() {
  const std::string dir = std::string(GAZELIGHT_BINARY_DIR) + "/test-output";
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write_diff_png(const std::string& name, std::span<const uint8_t> a, std::span<const uint8_t> b,
                           int width, int height) {
  std::vector<uint8_t> diff(static_cast<size_t>(width) * height * 4);
  for (size_t i = 0; i < diff.size() / 4; ++i) {
    int worst = 0;
    int grey = 0;
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(int{a[i * 4 + c]} - int{b[i * 4 + c]}));
      grey += a[i * 4 + c];
    }
    const auto dim = static_cast<uint8_t>(grey / 3 / 4);
    if (worst == 0) {
      diff[i * 4 + 0] = diff[i * 4 + 1] = diff[i * 4 + 2] = dim;
    } else {
      diff[i * 4 + 0] = static_cast<uint8_t>(std::min(255, 128 + worst * 4));
      diff[i * 4 + 1] = 0;
      diff[i * 4 + 2] = 0;
    }
    diff[i * 4 + 3] = 255;
  }
  const std::string path = artefact_dir() + "/" + name + "-diff.png";
  (void)platform::write_png(path, width, height, diff);
  (void)platform::write_png(artefact_dir() + "/" + name + "-actual.png", width, height, a);
  return path;
}

std::vector<uint8_t> to_rgba(const raster::ColorBuffer& buffer) {
  std::vector<uint8_t> out(static_cast<size_t>(buffer.width()) * buffer.height() * 4);
  for (int y = 0; y < buffer.height(); ++y) {
    for (int x = 0; x < buffer.width(); ++x) {
      const raster::Rgba8 p = buffer.pixel(x, y);
      uint8_t* o = &out[(static_cast<size_t>(y) * buffer.width() + x) * 4];
      o[0] = p.r;
      o[1] = p.g;
      o[2] = p.b;
      o[3] = p.a;
    }
  }
  return out;
}

std::string check_golden(const std::string& name, std::span<const uint8_t> rgba, int width, int height) {
  const std::string path = std::string(GAZELIGHT_SOURCE_DIR) + "/tests/golden/" + name + ".png";
  const char* update = std::getenv("GAZELIGHT_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    const Status written = platform::write_png(path, width, height, rgba);
    return written.ok() ? std::string() : written.error().message;
  }
  Result<platform::RgbaImage> golden = platform::load_image(path);
  if (!golden) {
    return golden.error().message + " (regenerate with tools/update-golden.sh)";
  }
  if (golden->width != width || golden->height != height) {
    return path + ": golden is " + std::to_string(golden->width) + "x" + std::to_string(golden->height) +
           ", render is " + std::to_string(width) + "x" + std::to_string(height);
  }
  // Alpha too: an RGBA8888 golden pins the alpha the render wrote (XRGB8888 renders read back as 255).
  const ImageDifference d = compare_rgba(rgba, golden->rgba, width, height, 0, /*with_alpha=*/true);
  if (d.differing_pixels == 0) {
    return {};
  }
  const std::string diff = write_diff_png(name, rgba, golden->rgba, width, height);
  return name + ": " + std::to_string(d.differing_pixels) + " pixels differ from " + path +
         " (max channel difference " + std::to_string(d.max_channel_difference) + ", alpha " +
         std::to_string(d.max_alpha_difference) + ", first at " + std::to_string(d.first_differing_x) + "," +
         std::to_string(d.first_differing_y) + "); diff image: " + diff;
}

}  // namespace gazelight::test
