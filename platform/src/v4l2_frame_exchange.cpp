// The newest-frame triple buffer between the capture thread and the frame loop.
#include "gazelight/platform/video_frame.hpp"

namespace gazelight::platform {

void NewestFrameExchange::publish() {
  // Release: the consumer that acquires this slot sees every byte written into it.
  const uint8_t previous = middle_.exchange(static_cast<uint8_t>(write_ | kFresh), std::memory_order_acq_rel);
  write_ = previous & kIndexMask;
}

const VideoFrame* NewestFrameExchange::take_newest() {
  if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return nullptr;
  const uint8_t previous = middle_.exchange(read_, std::memory_order_acq_rel);
  read_ = previous & kIndexMask;
  return &slots_[read_];
}

}  // namespace gazelight::platform
