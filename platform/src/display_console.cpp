#include <fcntl.h>
#include <linux/kd.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "gazelight/platform/display_console.hpp"
#include "gazelight/platform/display_restore.hpp"

namespace gazelight::platform {
namespace {
// KDSETMODE takes the mode by value; the restore table keeps a pointer to it.
constexpr int kTextMode = KD_TEXT;
}  // namespace

ConsoleGraphicsMode::ConsoleGraphicsMode() {
  // /dev/tty0 is the active VT; the controlling tty may be a serial line or a pseudo terminal.
  const int fd = open("/dev/tty0", O_RDWR | O_CLOEXEC);
  if (fd < 0) {
    note_ = std::string("console left as it is: cannot open /dev/tty0 (") + std::strerror(errno) + ")";
    return;
  }
  int mode = 0;
  if (ioctl(fd, KDGETMODE, &mode) != 0 || ioctl(fd, KDSETMODE, KD_GRAPHICS) != 0) {
    note_ =
        std::string("console left as it is: KDSETMODE on /dev/tty0 failed (") + std::strerror(errno) + ")";
    close(fd);
    return;
  }
  fd_ = fd;
  previous_mode_ = mode;
  if (previous_mode_ == KD_TEXT) restore_slot_ = register_restore(RestoreKind::kConsoleText, fd_, &kTextMode);
  note_ = "console switched to graphics mode (KD_GRAPHICS) on /dev/tty0; restored on exit";
}

ConsoleGraphicsMode::~ConsoleGraphicsMode() {
  if (fd_ < 0) return;
  unregister_restore(restore_slot_);
  ioctl(fd_, KDSETMODE, static_cast<unsigned long>(previous_mode_));
  close(fd_);
}

}  // namespace gazelight::platform
