// Two KMS outputs, one per eye, as one display with two heads (open_kms_pair()). Each present
// paces once (the left head's clock), queues the left and then the right page flip, and only then
// waits for the two events, so both eyes change at the same refresh (on one card, in the same
// vblank; on two cards, at each card's next one).
#include <memory>
#include <optional>
#include <string>

#include "display_kms_head.hpp"
#include "gazelight/platform/display_backends.hpp"

namespace gazelight::platform {
namespace {

/// The per-eye request inside a side-by-side one: half the width, and the timing with the
/// horizontal values and the pixel clock halved (the inverse of hmd::scanout_timing()'s doubling).
DisplayRequest per_eye_request(const DisplayRequest& scanout) {
  DisplayRequest eye = scanout;
  eye.width = scanout.width / 2;
  if (scanout.timing && scanout.timing->hdisplay == scanout.width) {
    DisplayTiming timing = *scanout.timing;
    timing.pixel_clock_khz /= 2;
    timing.hdisplay /= 2;
    timing.hsync_start /= 2;
    timing.hsync_end /= 2;
    timing.htotal /= 2;
    eye.timing = timing.valid() ? std::optional<DisplayTiming>(timing) : std::nullopt;
  }
  return eye;
}

Error head_error(const char* eye, const Error& error) {
  return Error{std::string(eye) + " eye: " + error.message};
}

class KmsPair final : public DisplayBackend {
 public:
  KmsPair(std::unique_ptr<detail::KmsHead> left, std::unique_ptr<detail::KmsHead> right)
      : left_(std::move(left)), right_(std::move(right)) {
    const DisplayInfo& l = left_->info();
    const DisplayInfo& r = right_->info();
    info_ = l;
    info_.device = l.device + "+" + r.device;
    info_.driver = l.driver + " + " + r.driver;
    info_.width = l.width + r.width;
    info_.height = l.height < r.height ? l.height : r.height;
    info_.notes.clear();
    info_.notes.push_back("two heads: left eye on " + l.device + " " + l.driver + " (" +
                          std::to_string(l.width) + "x" + std::to_string(l.height) + "), right eye on " +
                          r.device + " " + r.driver + " (" + std::to_string(r.width) + "x" +
                          std::to_string(r.height) +
                          "); both flipped for each frame, paced by the left head");
    for (const std::string& note : l.notes) info_.notes.push_back("left: " + note);
    for (const std::string& note : r.notes) info_.notes.push_back("right: " + note);
  }

  const DisplayInfo& info() const override { return info_; }
  raster::ColorView back_buffer() override { return left_->back_buffer(); }
  int head_count() const override { return 2; }
  raster::ColorView head_back_buffer(int head) override {
    return head == 1 ? right_->back_buffer() : left_->back_buffer();
  }

  Result<PresentResult> present() override { return present_at_parity(-1); }

  Result<PresentResult> present_at_parity(int parity) override {
    const std::optional<PacerTick> tick = left_->pace(parity);
    if (Status queued = left_->queue_flip(); !queued) return head_error("left", queued.error());
    const Status right_queued = right_->queue_flip();
    // The left flip is in flight either way: wait for it so the head stays consistent.
    Result<PresentResult> left_shown = left_->complete_flip(tick);
    if (!right_queued) return head_error("right", right_queued.error());
    Result<PresentResult> right_shown = right_->complete_flip(std::nullopt);
    if (!left_shown) return head_error("left", left_shown.error());
    if (!right_shown) return head_error("right", right_shown.error());
    return *left_shown;
  }

 private:
  // Destroyed right first: a right head sharing the left head's DRM file restores its CRTC while
  // the file is still DRM master.
  std::unique_ptr<detail::KmsHead> left_;
  std::unique_ptr<detail::KmsHead> right_;
  DisplayInfo info_;
};

}  // namespace

Result<std::unique_ptr<DisplayBackend>> open_kms_pair(const KmsOptions& left, const KmsOptions& right,
                                                      const DisplayRequest& request) {
  if (request.width % 2 != 0) {
    return Error{"two KMS heads need a side-by-side scan-out of even width, not " +
                 std::to_string(request.width)};
  }
  const DisplayRequest eye = per_eye_request(request);
  Result<std::unique_ptr<detail::KmsHead>> left_head = detail::open_kms_head(left, eye, {});
  if (!left_head) return head_error("left", left_head.error());
  detail::KmsHeadRole right_role;
  right_role.owns_console = false;
  if (right.device == left.device) right_role.same_card = left_head->get();
  Result<std::unique_ptr<detail::KmsHead>> right_head = detail::open_kms_head(right, eye, right_role);
  if (!right_head) return head_error("right", right_head.error());
  return std::unique_ptr<DisplayBackend>(
      std::make_unique<KmsPair>(std::move(*left_head), std::move(*right_head)));
}

}  // namespace gazelight::platform
