// MJPEG capture frames (decode_mjpeg(), video_convert.hpp): the SOI/EOI checks, stb_image's
// decode and the size check. The first two bytes give the expected width and height in units of
// 8 pixels (0: any size); the rest is the frame.
#include <span>
#include <vector>

#include "fuzz_target.hpp"
#include "gazelight/platform/video_convert.hpp"

GAZELIGHT_FUZZ_TARGET(video_mjpeg) {
  if (size < 2) return 0;
  const int expected_width = data[0] * 8;
  const int expected_height = data[1] * 8;
  std::vector<uint8_t> rgb;
  (void)gazelight::platform::decode_mjpeg(std::span<const uint8_t>(data + 2, size - 2), expected_width,
                                          expected_height, rgb);
  return 0;
}
