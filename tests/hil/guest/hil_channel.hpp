// The guest's side of the HIL control channel (/dev/ttyS1): asks the host for a QEMU screendump
// and waits until it has been taken. Shared by every guest test binary.
#pragma once

#include <string>

#include "gazelight/core/result.hpp"

namespace gazelight::hil {

/// Asks the host to save the current scan-out as NAME.ppm; returns once it is written. `device`
/// is the QEMU id of another display device (hil.py --device ...,id=NAME); empty: the first one.
Status request_screendump(const std::string& name, const std::string& device = "");

/// Path of the first /dev/fbN whose sysfs name contains `name_part`, or "" when none does.
std::string find_framebuffer(const std::string& name_part);

}  // namespace gazelight::hil
