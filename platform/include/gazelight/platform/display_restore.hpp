// Putting the screen back: console mode and video mode restored on exit and on SIGINT/SIGTERM.
//
// Each backend registers what to undo (raw ioctl arguments prepared at open time) so that a
// signal handler can restore with async-signal-safe ioctl() calls only, then let the signal end
// the process. A normal exit restores through the backends' destructors.
#pragma once

#include <cstdint>

namespace gazelight::platform {

/// Installs the SIGINT/SIGTERM handlers (idempotent; backends call it when they open).
/// With `graceful` the first signal only sets stop_requested() so the frame loop can end and
/// destroy the backend normally; a second signal restores and ends the process at once.
void install_display_signal_handlers(bool graceful = false);

/// True once SIGINT or SIGTERM arrived while graceful handling is on.
bool stop_requested();

/// Kinds of undo actions (see display_restore.cpp for their arguments).
enum class RestoreKind : uint8_t { kFbdevMode, kKmsCrtc, kConsoleText };

/// Registers an undo action; returns a slot for unregister_restore(), or -1 when the table is full.
/// `args` must stay valid until unregistered (backends keep it in their own state).
int register_restore(RestoreKind kind, int fd, const void* args);
void unregister_restore(int slot);

/// Runs every registered action now (what the signal handler does), newest first.
void run_emergency_restore();

}  // namespace gazelight::platform
