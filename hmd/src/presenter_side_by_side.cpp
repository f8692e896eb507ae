// Side-by-side: left eye in columns [0, W), right eye in [W, 2W) of one scan-out.
#include <array>

#include "gazelight/platform/display_convert.hpp"
#include "presenter_common.hpp"

namespace gazelight::hmd {
namespace {

class SideBySidePresenter final : public Presenter {
 public:
  SideBySidePresenter(platform::DisplayBackend& display, int eye_width, int eye_height)
      : display_(display), eye_width_(eye_width), eye_height_(eye_height) {}

  std::span<const Eye> next_eyes() const override { return kEyes; }

  Status present(std::span<const EyeImage> images) override {
    const EyeImage* left = detail::find_eye(images, Eye::kLeft);
    const EyeImage* right = detail::find_eye(images, Eye::kRight);
    if (left == nullptr) return detail::missing_eye_error("side-by-side", Eye::kLeft);
    if (right == nullptr) return detail::missing_eye_error("side-by-side", Eye::kRight);
    const raster::ColorView target = display_.back_buffer();
    platform::blit(detail::crop(left->pixels, eye_width_, eye_height_), target, 0, 0);
    platform::blit(detail::crop(right->pixels, eye_width_, eye_height_), target, eye_width_, 0);
    Result<platform::PresentResult> shown = display_.present();
    if (!shown) return shown.error();
    ++stats_.frames_presented;
    stats_.last_refresh_index = shown->refresh_index;
    return {};
  }

  const PresenterStats& stats() const override { return stats_; }

 private:
  static constexpr std::array<Eye, 2> kEyes{Eye::kLeft, Eye::kRight};
  platform::DisplayBackend& display_;
  int eye_width_;
  int eye_height_;
  PresenterStats stats_;
};

}  // namespace

std::unique_ptr<Presenter> make_side_by_side_presenter(platform::DisplayBackend& display, int eye_width,
                                                       int eye_height) {
  return std::make_unique<SideBySidePresenter>(display, eye_width, eye_height);
}

}  // namespace gazelight::hmd
