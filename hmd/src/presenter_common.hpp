// Helpers shared by the presenters.
#pragma once

#include <span>

#include "gazelight/hmd/presenter.hpp"

namespace gazelight::hmd::detail {

/// The image for `eye` in `images`, or null.
inline const EyeImage* find_eye(std::span<const EyeImage> images, Eye eye) {
  for (const EyeImage& image : images) {
    if (image.eye == eye && image.pixels.pixels != nullptr) return &image;
  }
  return nullptr;
}

/// The eye image limited to the eye size (a larger image is cropped to its top-left W×H).
inline raster::ColorView crop(const raster::ColorView& view, int width, int height) {
  raster::ColorView cropped = view;
  cropped.width = view.width < width ? view.width : width;
  cropped.height = view.height < height ? view.height : height;
  return cropped;
}

Status missing_eye_error(const char* presenter, Eye eye);

}  // namespace gazelight::hmd::detail
