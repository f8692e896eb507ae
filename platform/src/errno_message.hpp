// The C library's message for the current errno, shared by the device backends' error texts.
#pragma once

#include <cerrno>
#include <cstring>
#include <string>

namespace gazelight::platform {

/// strerror(errno), read at the call: "No such file or directory". (The V4L2 code's
/// v4l2::errno_text(int) adds the errno's name: "ENOENT (No such file or directory)".)
inline std::string errno_message() {
  return std::strerror(errno);
}

}  // namespace gazelight::platform
