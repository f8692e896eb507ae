// What the guest kernel says is on screen, read the way any DRM client or VT user could: the CRTC
// of a card's first connector, and the VT's text/graphics mode. Shared by the display guest tests.
#pragma once

#include <cstdint>
#include <string>

namespace gazelight::hil {

/// A card's first CRTC as the kernel reports it (zeros when the card cannot be opened).
struct CrtcState {
  uint32_t buffer_id = 0;
  int width = 0;
  int height = 0;
};
CrtcState crtc_state(const std::string& card = "/dev/dri/card0");

/// KDGETMODE of /dev/tty0 (KD_TEXT or KD_GRAPHICS), -1 when it cannot be read.
int console_mode();

}  // namespace gazelight::hil
