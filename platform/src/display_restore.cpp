// The undo table the SIGINT/SIGTERM handler runs. Only ioctl(), signal() and raise() are called
// from the handler: all are async-signal-safe.
#include <linux/fb.h>
#include <linux/kd.h>
#include <sys/ioctl.h>
#include <xf86drm.h>

#include <array>
#include <atomic>
#include <csignal>
#include <mutex>

#include "gazelight/platform/display_restore.hpp"

namespace gazelight::platform {
namespace {

struct RestoreEntry {
  std::atomic<bool> used{false};
  RestoreKind kind = RestoreKind::kConsoleText;
  int fd = -1;
  // kFbdevMode: const fb_var_screeninfo*; kKmsCrtc: const drm_mode_crtc*; kConsoleText: const int*
  // (the KDSETMODE value).
  const void* args = nullptr;
};

constexpr size_t kMaxEntries = 8;
std::array<RestoreEntry, kMaxEntries> entries;
std::mutex registration_mutex;
volatile std::sig_atomic_t stop_flag = 0;
std::atomic<bool> graceful_mode{false};
std::atomic<bool> handlers_installed{false};

void run_entry(const RestoreEntry& entry) {
  switch (entry.kind) {
    case RestoreKind::kFbdevMode:
      ioctl(entry.fd, FBIOPUT_VSCREENINFO, entry.args);
      break;
    case RestoreKind::kKmsCrtc:
      ioctl(entry.fd, DRM_IOCTL_MODE_SETCRTC, entry.args);
      break;
    case RestoreKind::kConsoleText:
      ioctl(entry.fd, KDSETMODE, static_cast<unsigned long>(*static_cast<const int*>(entry.args)));
      break;
  }
}

void on_stop_signal(int signal_number) {
  if (graceful_mode.load() && stop_flag == 0) {
    stop_flag = 1;
    return;
  }
  run_emergency_restore();
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

void install_display_signal_handlers(bool graceful) {
  if (graceful) graceful_mode.store(true);
  if (handlers_installed.exchange(true)) return;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stop_requested() {
  return stop_flag != 0;
}

int register_restore(RestoreKind kind, int fd, const void* args) {
  std::lock_guard lock(registration_mutex);
  for (size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].used.load()) continue;
    entries[i].kind = kind;
    entries[i].fd = fd;
    entries[i].args = args;
    entries[i].used.store(true);
    return static_cast<int>(i);
  }
  return -1;
}

void unregister_restore(int slot) {
  if (slot < 0 || slot >= static_cast<int>(entries.size())) return;
  std::lock_guard lock(registration_mutex);
  entries[static_cast<size_t>(slot)].used.store(false);
}

void run_emergency_restore() {
  for (size_t i = entries.size(); i-- > 0;) {
    if (entries[i].used.load()) run_entry(entries[i]);
  }
}

}  // namespace gazelight::platform
