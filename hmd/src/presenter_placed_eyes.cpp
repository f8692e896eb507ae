// Presenters that place every eye of one frame into one scan-out at a fixed column and present once:
//   mono          the centre eye at the top left (debugging without stereo);
//   side-by-side  left eye in columns [0, W), right eye in [W, 2W); on a display with two heads
//                 (one output per eye) each eye fills its own head's back buffer instead.
#include <array>
#include <span>

#include "gazelight/platform/display_convert.hpp"
#include "presenter_common.hpp"

namespace gazelight::hmd {
namespace {

class PlacedEyesPresenter final : public Presenter {
 public:
  /// `eyes[i]` goes to column `columns[i]`; `count` is 1 or 2.
  PlacedEyesPresenter(const char* name, platform::DisplayBackend& display, int eye_width, int eye_height,
                      std::array<Eye, 2> eyes, std::array<int, 2> columns, size_t count)
      : name_(name),
        display_(display),
        eye_width_(eye_width),
        eye_height_(eye_height),
        eyes_(eyes),
        columns_(columns),
        count_(count) {}

  std::span<const Eye> next_eyes() const override { return std::span<const Eye>(eyes_).first(count_); }

  Status present(std::span<const EyeImage> images) override {
    std::array<const EyeImage*, 2> found{};
    // Every eye is checked before the back buffer is touched, so a missing eye leaves it unchanged.
    for (size_t i = 0; i < count_; ++i) {
      found[i] = detail::find_eye(images, eyes_[i]);
      if (found[i] == nullptr) return detail::missing_eye_error(name_, eyes_[i]);
    }
    const bool head_per_eye = count_ == 2 && display_.head_count() == 2;
    const raster::ColorView target = display_.back_buffer();
    for (size_t i = 0; i < count_; ++i) {
      const raster::ColorView eye = detail::crop(found[i]->pixels, eye_width_, eye_height_);
      if (head_per_eye) {
        platform::blit(eye, display_.head_back_buffer(static_cast<int>(i)), 0, 0);
      } else {
        platform::blit(eye, target, columns_[i], 0);
      }
    }
    Result<platform::PresentResult> shown = display_.present();
    if (!shown) return shown.error();
    ++stats_.frames_presented;
    stats_.last_refresh_index = shown->refresh_index;
    return {};
  }

  const PresenterStats& stats() const override { return stats_; }

 private:
  const char* name_;
  platform::DisplayBackend& display_;
  int eye_width_;
  int eye_height_;
  std::array<Eye, 2> eyes_;
  std::array<int, 2> columns_;
  size_t count_;
  PresenterStats stats_;
};

}  // namespace

std::unique_ptr<Presenter> make_mono_presenter(platform::DisplayBackend& display, int eye_width,
                                               int eye_height) {
  return std::make_unique<PlacedEyesPresenter>("mono", display, eye_width, eye_height,
                                               std::array{Eye::kCentre, Eye::kCentre}, std::array{0, 0}, 1);
}

std::unique_ptr<Presenter> make_side_by_side_presenter(platform::DisplayBackend& display, int eye_width,
                                                       int eye_height) {
  return std::make_unique<PlacedEyesPresenter>("side-by-side", display, eye_width, eye_height,
                                               std::array{Eye::kLeft, Eye::kRight}, std::array{0, eye_width},
                                               2);
}

}  // namespace gazelight::hmd
