// Frame-sequential: one eye per refresh. The eye for the next frame is the parity of the refresh
// it is expected to go out at (the last refresh index the display reported, plus one), so a
// missed refresh does not swap the eyes for good: the next frame realigns with the counter.
#include "gazelight/hmd/sync_code.hpp"
#include "gazelight/platform/display_convert.hpp"
#include "presenter_common.hpp"

namespace gazelight::hmd {
namespace {

class FrameSequentialPresenter final : public Presenter {
 public:
  FrameSequentialPresenter(platform::DisplayBackend& display, int eye_width, int eye_height,
                           PresenterOptions options)
      : display_(display), eye_width_(eye_width), eye_height_(eye_height), options_(options) {}

  std::span<const Eye> next_eyes() const override { return {&next_eye_, 1}; }

  Status present(std::span<const EyeImage> images) override {
    const EyeImage* image = detail::find_eye(images, next_eye_);
    if (image == nullptr) return detail::missing_eye_error("frame-sequential", next_eye_);
    const raster::ColorView target = display_.back_buffer();
    platform::blit(detail::crop(image->pixels, eye_width_, eye_height_), target, 0, 0);
    if (options_.sync_code) {
      raster::ColorView eye_area = target;
      eye_area.width = eye_width_ < target.width ? eye_width_ : target.width;
      eye_area.height = eye_height_ < target.height ? eye_height_ : target.height;
      draw_sync_code(eye_area, next_eye_);
    }
    Result<platform::PresentResult> shown = display_.present_at_parity(next_eye_ == Eye::kLeft ? 0 : 1);
    if (!shown) return shown.error();
    if (eye_for_refresh(shown->refresh_index) != next_eye_) ++stats_.parity_slips;
    ++stats_.frames_presented;
    stats_.last_refresh_index = shown->refresh_index;
    next_eye_ = eye_for_refresh(shown->refresh_index + 1);
    return {};
  }

  const PresenterStats& stats() const override { return stats_; }

 private:
  platform::DisplayBackend& display_;
  int eye_width_;
  int eye_height_;
  PresenterOptions options_;
  Eye next_eye_ = Eye::kLeft;
  PresenterStats stats_;
};

}  // namespace

std::unique_ptr<Presenter> make_frame_sequential_presenter(platform::DisplayBackend& display, int eye_width,
                                                           int eye_height, PresenterOptions options) {
  return std::make_unique<FrameSequentialPresenter>(display, eye_width, eye_height, options);
}

}  // namespace gazelight::hmd
