// MJPEG capture frames (decode_mjpeg(), video_convert.hpp): the SOI/EOI checks, stb_image's
// decode and the size check. The first two bytes give the stream's width and height as (n + 1) × 8
// pixels, as the capture always passes them (no "any size": a header may then claim up to
// kMaxImageSize² pixels, which decode, slowly, by design); the rest is the frame.
#include <span>
#include <vector>

#include "fuzz_target.hpp"
#include "gazelight/platform/video_convert.hpp"

GAZELIGHT_FUZZ_TARGET(video_mjpeg) {
  if (size < 2) return 0;
  const int expected_width = (data[0] + 1) * 8;
  const int expected_height = (data[1] + 1) * 8;
  std::vector<uint8_t> rgb;
  (void)gazelight::platform::decode_mjpeg(std::span<const uint8_t>(data + 2, size - 2), expected_width,
                                          expected_height, rgb);
  return 0;
}
