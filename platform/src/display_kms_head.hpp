// One KMS output (connector, CRTC, two dumb buffers) with its present() split into steps, so that
// the two heads of open_kms_pair() are flipped for the same refresh: pace once, queue both flips,
// then wait for both events. Internal to platform/.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "gazelight/core/result.hpp"
#include "gazelight/platform/display.hpp"
#include "gazelight/platform/display_backends.hpp"
#include "gazelight/platform/display_pacer.hpp"

namespace gazelight::platform::detail {

class KmsHead : public DisplayBackend {
 public:
  /// Waits for the timer pacer's tick when the driver has no usable vblank counter; nothing
  /// otherwise (the flip event then paces). `parity` as in present_at_parity().
  virtual std::optional<PacerTick> pace(int parity) = 0;
  /// Queues the page flip to the back buffer with an event; does not wait for it.
  virtual Status queue_flip() = 0;
  /// Waits for the queued flip's event and makes the back buffer the front one. Events for other
  /// heads sharing the DRM file are dispatched to them on the way. `tick` is what pace() returned.
  virtual Result<PresentResult> complete_flip(std::optional<PacerTick> tick) = 0;

  /// The open DRM file, the connector and the CRTC in use: a second head on the same card shares
  /// the file (DRM master belongs to an open file) and takes another connector and CRTC.
  virtual int drm_fd() const = 0;
  virtual uint32_t connector_id() const = 0;
  virtual uint32_t crtc_id() const = 0;
};

/// How a head relates to the other one of a pair.
struct KmsHeadRole {
  /// Head 0 owns the console (switches it to graphics and back); head 1 leaves it to head 0.
  bool owns_console = true;
  /// The other head when it is on the same device: its DRM file is shared and its connector and
  /// CRTC are not taken again. Must outlive this head.
  const KmsHead* same_card = nullptr;
};

Result<std::unique_ptr<KmsHead>> open_kms_head(const KmsOptions& options, const DisplayRequest& request,
                                               const KmsHeadRole& role);

}  // namespace gazelight::platform::detail
