#include "guest_display_state.hpp"

#include <fcntl.h>
#include <linux/kd.h>
#include <sys/ioctl.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

namespace gazelight::hil {

CrtcState crtc_state(const std::string& card) {
  CrtcState state;
  const int fd = open(card.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return state;
  if (drmModeRes* res = drmModeGetResources(fd)) {
    if (res->count_crtcs > 0) {
      if (drmModeCrtc* crtc = drmModeGetCrtc(fd, res->crtcs[0])) {
        state.buffer_id = crtc->buffer_id;
        state.width = crtc->mode_valid ? crtc->mode.hdisplay : 0;
        state.height = crtc->mode_valid ? crtc->mode.vdisplay : 0;
        drmModeFreeCrtc(crtc);
      }
    }
    drmModeFreeResources(res);
  }
  close(fd);
  return state;
}

int console_mode() {
  const int fd = open("/dev/tty0", O_RDWR | O_CLOEXEC);
  int mode = -1;
  if (fd >= 0) {
    ioctl(fd, KDGETMODE, &mode);
    close(fd);
  }
  return mode;
}

}  // namespace gazelight::hil
