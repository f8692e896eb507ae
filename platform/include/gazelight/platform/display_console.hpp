// The Linux virtual terminal's text/graphics mode: fbcon must stop drawing (text, the blinking
// cursor) over a frame while gazelight owns the screen.
#pragma once

#include <string>

namespace gazelight::platform {

/// Switches the active VT to KD_GRAPHICS while alive and back to its previous mode afterwards
/// (also from the signal handler). Without a VT (no /dev/tty0, no permission) it does nothing
/// and says so in note().
class ConsoleGraphicsMode {
 public:
  ConsoleGraphicsMode();
  ~ConsoleGraphicsMode();
  ConsoleGraphicsMode(const ConsoleGraphicsMode&) = delete;
  ConsoleGraphicsMode& operator=(const ConsoleGraphicsMode&) = delete;

  bool active() const { return fd_ >= 0; }
  const std::string& note() const { return note_; }

 private:
  int fd_ = -1;
  int previous_mode_ = 0;
  int restore_slot_ = -1;
  std::string note_;
};

}  // namespace gazelight::platform
