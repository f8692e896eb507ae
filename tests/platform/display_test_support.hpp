// A display request that sets only the size, for the display backend tests (display_tests).
#pragma once

#include "gazelight/platform/display.hpp"

namespace gazelight::platform::display_test {

inline DisplayRequest sized(int width, int height) {
  DisplayRequest request;
  request.width = width;
  request.height = height;
  return request;
}

}  // namespace gazelight::platform::display_test
