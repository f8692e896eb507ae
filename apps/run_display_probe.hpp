// A display backend wrapper that remembers what the last present() reported (refresh index and the
// display's own time for it), so the frame loop can compute motion-to-photon from the display's clock
// while presenters keep their plain Status interface.
#pragma once

#include "gazelight/platform/display.hpp"

namespace gazelight::apps {

class DisplayProbe final : public platform::DisplayBackend {
 public:
  explicit DisplayProbe(platform::DisplayBackend& display) : display_(display) {}

  const platform::DisplayInfo& info() const override { return display_.info(); }
  raster::ColorView back_buffer() override { return display_.back_buffer(); }
  Result<platform::PresentResult> present() override { return remember(display_.present()); }
  Result<platform::PresentResult> present_at_parity(int parity) override {
    return remember(display_.present_at_parity(parity));
  }
  // Two-head displays (one output per eye) keep their heads through the wrapper.
  int head_count() const override { return display_.head_count(); }
  raster::ColorView head_back_buffer(int head) override { return display_.head_back_buffer(head); }

  /// What the last successful present reported; `presented()` is false before the first.
  const platform::PresentResult& last() const { return last_; }
  bool presented() const { return presented_; }

 private:
  Result<platform::PresentResult> remember(Result<platform::PresentResult> shown) {
    if (shown.ok()) {
      last_ = shown.value();
      presented_ = true;
    }
    return shown;
  }

  platform::DisplayBackend& display_;
  platform::PresentResult last_;
  bool presented_ = false;
};

}  // namespace gazelight::apps
