#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "gazelight/hmd/presenter.hpp"
#include "gazelight/hmd/sync_code.hpp"

namespace gazelight::hmd {
namespace {

using raster::PixelFormat;

/// A display in memory: records each presented frame and reports scripted refresh indices.
class RecordingDisplay final : public platform::DisplayBackend {
 public:
  RecordingDisplay(int width, int height, PixelFormat format) : back_(width, height, format) {
    info_.backend = "test";
    info_.width = width;
    info_.height = height;
    info_.format = format;
  }
  const platform::DisplayInfo& info() const override { return info_; }
  raster::ColorView back_buffer() override { return back_.view(); }
  Result<platform::PresentResult> present() override {
    frames.push_back(back_);
    const uint64_t index = next_index_;
    next_index_ += skip_next_ ? 2 : 1;
    skip_next_ = false;
    return platform::PresentResult{index, 0};
  }
  /// Behaves as a timer-paced backend: a late frame waits for a refresh of the asked parity.
  Result<platform::PresentResult> present_at_parity(int parity) override {
    if (!honour_parity) return present();
    if (skip_next_) ++next_index_;  // late by one refresh
    skip_next_ = false;
    if (next_index_ % 2 != static_cast<uint64_t>(parity)) ++next_index_;
    return present();
  }
  /// The next frame after this one goes out one refresh late.
  void miss_next_refresh() { skip_next_ = true; }

  bool honour_parity = false;

  std::vector<raster::ColorBuffer> frames;

 private:
  platform::DisplayInfo info_;
  raster::ColorBuffer back_;
  uint64_t next_index_ = 0;
  bool skip_next_ = false;
};

raster::ColorBuffer solid(int w, int h, raster::Rgba8 c) {
  raster::ColorBuffer b(w, h, PixelFormat::kRgba8888);
  b.clear(c);
  return b;
}

constexpr raster::Rgba8 kRed{255, 0, 0, 255};
constexpr raster::Rgba8 kBlue{0, 0, 255, 255};

TEST(SideBySidePresenter, LeftEyeInLeftHalfRightEyeInRightHalf) {
  RecordingDisplay display(1280, 480, PixelFormat::kXrgb8888);
  Result<std::unique_ptr<Presenter>> presenter = make_presenter(find_profile("v8").value(), display);
  ASSERT_TRUE(presenter.ok()) << presenter.error().message;
  const auto eyes = (*presenter)->next_eyes();
  ASSERT_EQ(eyes.size(), 2u);
  raster::ColorBuffer left = solid(640, 480, kRed);
  raster::ColorBuffer right = solid(640, 480, kBlue);
  const EyeImage images[] = {{Eye::kLeft, left.view()}, {Eye::kRight, right.view()}};
  ASSERT_TRUE((*presenter)->present(images).ok());
  ASSERT_EQ(display.frames.size(), 1u);
  const raster::ColorBuffer& frame = display.frames[0];
  EXPECT_EQ(frame.pixel(0, 0), kRed);
  EXPECT_EQ(frame.pixel(639, 479), kRed);
  EXPECT_EQ(frame.pixel(640, 0), kBlue);
  EXPECT_EQ(frame.pixel(1279, 479), kBlue);
  EXPECT_EQ((*presenter)->stats().frames_presented, 1u);
}

TEST(SideBySidePresenter, MissingEyeIsAnError) {
  RecordingDisplay display(1280, 480, PixelFormat::kXrgb8888);
  auto presenter = make_side_by_side_presenter(display, 640, 480);
  raster::ColorBuffer left = solid(640, 480, kRed);
  const EyeImage images[] = {{Eye::kLeft, left.view()}};
  Status s = presenter->present(images);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("right eye"), std::string::npos);
  EXPECT_TRUE(display.frames.empty());
}

TEST(Presenter, DisplayTooSmallForProfileIsAnError) {
  RecordingDisplay display(800, 600, PixelFormat::kXrgb8888);
  Result<std::unique_ptr<Presenter>> presenter = make_presenter(find_profile("v8").value(), display);
  ASSERT_FALSE(presenter.ok());
  EXPECT_NE(presenter.error().message.find("1280x480"), std::string::npos) << presenter.error().message;
  EXPECT_NE(presenter.error().message.find("800x600"), std::string::npos) << presenter.error().message;
}

/// A display with one output per eye, as open_kms_pair() makes: each head its own buffer.
class TwoHeadDisplay final : public platform::DisplayBackend {
 public:
  TwoHeadDisplay(int eye_width, int eye_height)
      : heads_{raster::ColorBuffer(eye_width, eye_height, PixelFormat::kXrgb8888),
               raster::ColorBuffer(eye_width, eye_height, PixelFormat::kXrgb8888)} {
    info_.backend = "test";
    info_.width = 2 * eye_width;
    info_.height = eye_height;
  }
  const platform::DisplayInfo& info() const override { return info_; }
  raster::ColorView back_buffer() override { return heads_[0].view(); }
  int head_count() const override { return 2; }
  raster::ColorView head_back_buffer(int head) override { return heads_[head == 1 ? 1 : 0].view(); }
  Result<platform::PresentResult> present() override {
    shown = {heads_[0], heads_[1]};
    ++presents;
    return platform::PresentResult{presents - 1, 0};
  }
  std::vector<raster::ColorBuffer> shown;
  uint64_t presents = 0;

 private:
  platform::DisplayInfo info_;
  std::array<raster::ColorBuffer, 2> heads_;
};

TEST(SideBySidePresenter, TwoHeadsGetOneEyeEachInOnePresent) {
  TwoHeadDisplay display(640, 480);
  Result<std::unique_ptr<Presenter>> presenter = make_presenter(find_profile("v8").value(), display);
  ASSERT_TRUE(presenter.ok()) << presenter.error().message;
  raster::ColorBuffer left = solid(640, 480, kRed);
  raster::ColorBuffer right = solid(640, 480, kBlue);
  const EyeImage images[] = {{Eye::kLeft, left.view()}, {Eye::kRight, right.view()}};
  ASSERT_TRUE((*presenter)->present(images).ok());
  EXPECT_EQ(display.presents, 1u);
  ASSERT_EQ(display.shown.size(), 2u);
  EXPECT_EQ(display.shown[0].pixel(0, 0), kRed);
  EXPECT_EQ(display.shown[0].pixel(639, 479), kRed);
  EXPECT_EQ(display.shown[1].pixel(0, 0), kBlue);
  EXPECT_EQ(display.shown[1].pixel(639, 479), kBlue);
}

TEST(Presenter, FrameSequentialOnTwoHeadsIsAnError) {
  TwoHeadDisplay display(800, 600);
  Result<std::unique_ptr<Presenter>> presenter = make_presenter(find_profile("5dt-800").value(), display);
  ASSERT_FALSE(presenter.ok());
  EXPECT_NE(presenter.error().message.find("one head per eye"), std::string::npos)
      << presenter.error().message;
}

/// Renders what the frame loop would: each requested eye, in its colour.
std::vector<Eye> run_frames(Presenter& presenter, RecordingDisplay& display, int count, int miss_after = -1) {
  raster::ColorBuffer left = solid(800, 600, kRed);
  raster::ColorBuffer right = solid(800, 600, kBlue);
  std::vector<Eye> asked;
  for (int i = 0; i < count; ++i) {
    const auto eyes = presenter.next_eyes();
    EXPECT_EQ(eyes.size(), 1u);
    asked.push_back(eyes[0]);
    const EyeImage image{eyes[0], eyes[0] == Eye::kLeft ? left.view() : right.view()};
    if (i == miss_after) display.miss_next_refresh();
    EXPECT_TRUE(presenter.present({&image, 1}).ok());
  }
  return asked;
}

TEST(FrameSequentialPresenter, AlternatesEyesWithSyncCode) {
  RecordingDisplay display(800, 600, PixelFormat::kXrgb8888);
  Result<std::unique_ptr<Presenter>> presenter =
      make_presenter(find_profile("5dt-800").value(), display, PresenterOptions{.sync_code = true});
  ASSERT_TRUE(presenter.ok());
  const std::vector<Eye> asked = run_frames(**presenter, display, 6);
  EXPECT_EQ(asked,
            (std::vector<Eye>{Eye::kLeft, Eye::kRight, Eye::kLeft, Eye::kRight, Eye::kLeft, Eye::kRight}));
  ASSERT_EQ(display.frames.size(), asked.size()) << "one presented frame per refresh";
  for (size_t i = 0; i < display.frames.size(); ++i) {
    const raster::ColorBuffer& frame = display.frames[i];
    EXPECT_EQ(read_sync_code(const_cast<raster::ColorBuffer&>(frame).view()), asked[i]) << "frame " << i;
    EXPECT_EQ(frame.pixel(400, 300), asked[i] == Eye::kLeft ? kRed : kBlue) << "frame " << i;
  }
  EXPECT_EQ((*presenter)->stats().parity_slips, 0u);
}

TEST(FrameSequentialPresenter, ParityFollowsTheRefreshCounterAfterAMiss) {
  RecordingDisplay display(800, 600, PixelFormat::kXrgb8888);
  auto presenter = make_frame_sequential_presenter(display, 800, 600);
  // Frame 1 (right, meant for refresh 1) goes out at refresh 2, an even (left) refresh.
  const std::vector<Eye> asked = run_frames(*presenter, display, 5, 0);
  // Refreshes: 0 (L), 2 (slip), then the presenter realigns: 3 is R, 4 L, 5 R.
  EXPECT_EQ(asked, (std::vector<Eye>{Eye::kLeft, Eye::kRight, Eye::kRight, Eye::kLeft, Eye::kRight}));
  EXPECT_EQ(presenter->stats().parity_slips, 1u);
  EXPECT_EQ(presenter->stats().last_refresh_index, 5u);
  // Without the sync code option the bottom row is the eye image.
  EXPECT_EQ(display.frames[0].pixel(10, 599), kRed);
}

TEST(FrameSequentialPresenter, TimerPacedBackendKeepsStrictAlternation) {
  RecordingDisplay display(800, 600, PixelFormat::kXrgb8888);
  display.honour_parity = true;
  auto presenter = make_frame_sequential_presenter(display, 800, 600, PresenterOptions{.sync_code = true});
  const std::vector<Eye> asked = run_frames(*presenter, display, 5, 0);
  EXPECT_EQ(asked, (std::vector<Eye>{Eye::kLeft, Eye::kRight, Eye::kLeft, Eye::kRight, Eye::kLeft}));
  EXPECT_EQ(presenter->stats().parity_slips, 0u);
  EXPECT_EQ(presenter->stats().last_refresh_index, 6u);  // refresh 2 was held: 0, 3, 4, 5, 6
}

TEST(MonoPresenter, CentreEyeOnly) {
  RecordingDisplay display(640, 480, PixelFormat::kRgb565);
  auto presenter = make_mono_presenter(display, 640, 480);
  ASSERT_EQ(presenter->next_eyes().size(), 1u);
  EXPECT_EQ(presenter->next_eyes()[0], Eye::kCentre);
  raster::ColorBuffer centre = solid(640, 480, {255, 255, 0, 255});
  const EyeImage image{Eye::kCentre, centre.view()};
  ASSERT_TRUE(presenter->present({&image, 1}).ok());
  EXPECT_EQ(display.frames[0].pixel(320, 240), (raster::Rgba8{255, 255, 0, 255}));
  const EyeImage wrong{Eye::kLeft, centre.view()};
  EXPECT_FALSE(presenter->present({&wrong, 1}).ok());
}

}  // namespace
}  // namespace gazelight::hmd
