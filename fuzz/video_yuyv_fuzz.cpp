// Captured raw video frames to RGBA (video_convert.hpp): YUYV, RGB24, BGR24 and BGRX32 frames of
// any size the capture accepts, top-down and bottom-up, and their mean luminance. The first five
// bytes give the format, width, height, row padding and luminance step; the rest are the pixels
// (zero-padded or cut to the frame's size, as the capture copies exactly stride × height bytes).
#include <vector>

#include "fuzz_target.hpp"
#include "gazelight/platform/video_convert.hpp"

GAZELIGHT_FUZZ_TARGET(video_yuyv) {
  using namespace gazelight::platform;
  if (size < 5) return 0;
  VideoFrame frame;
  frame.format = static_cast<VideoPixelFormat>(data[0] % 4);
  frame.width = 1 + data[1] % 96;
  if (frame.format == VideoPixelFormat::kYuyv && frame.width % 2 != 0) ++frame.width;
  frame.height = 1 + data[2] % 64;
  frame.stride = frame.width * video_bytes_per_pixel(frame.format) + data[3] % 16;
  const int step = 1 + data[4] % 8;
  frame.bytes.assign(data + 5, data + size);
  frame.bytes.resize(static_cast<size_t>(frame.stride) * static_cast<size_t>(frame.height));
  frame.index = 1;
  std::vector<gazelight::raster::Rgba8> rgba(static_cast<size_t>(frame.width) *
                                             static_cast<size_t>(frame.height));
  video_frame_to_rgba(frame, rgba);
  video_frame_to_rgba_bottom_up(frame, rgba);
  (void)video_frame_mean_luminance(frame, step);
  return 0;
}
