// Mono: the centre eye at the top left of the scan-out (debugging without stereo).
#include <array>

#include "gazelight/platform/display_convert.hpp"
#include "presenter_common.hpp"

namespace gazelight::hmd {
namespace {

class MonoPresenter final : public Presenter {
 public:
  MonoPresenter(platform::DisplayBackend& display, int eye_width, int eye_height)
      : display_(display), eye_width_(eye_width), eye_height_(eye_height) {}

  std::span<const Eye> next_eyes() const override { return kEyes; }

  Status present(std::span<const EyeImage> images) override {
    const EyeImage* image = detail::find_eye(images, Eye::kCentre);
    if (image == nullptr) return detail::missing_eye_error("mono", Eye::kCentre);
    platform::blit(detail::crop(image->pixels, eye_width_, eye_height_), display_.back_buffer(), 0, 0);
    Result<platform::PresentResult> shown = display_.present();
    if (!shown) return shown.error();
    ++stats_.frames_presented;
    stats_.last_refresh_index = shown->refresh_index;
    return {};
  }

  const PresenterStats& stats() const override { return stats_; }

 private:
  static constexpr std::array<Eye, 1> kEyes{Eye::kCentre};
  platform::DisplayBackend& display_;
  int eye_width_;
  int eye_height_;
  PresenterStats stats_;
};

}  // namespace

std::unique_ptr<Presenter> make_mono_presenter(platform::DisplayBackend& display, int eye_width,
                                               int eye_height) {
  return std::make_unique<MonoPresenter>(display, eye_width, eye_height);
}

}  // namespace gazelight::hmd
