// Captured video frames to RGBA: integer YUYV → RGB (BT.601), RGB24/BGR24/BGRX32 repacking, the
// frame's mean luminance, and MJPEG decoding with stb_image.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/platform/video_frame.hpp"
#include "gazelight/raster/pixel_format.hpp"

namespace gazelight::platform {

/// BT.601 limited-range YCbCr → RGB in 8.8 fixed point, rounded, clamped to [0, 255]:
///   C = Y − 16, D = U − 128, E = V − 128
///   R = clamp((298·C + 409·E + 128) >> 8)
///   G = clamp((298·C − 100·D − 208·E + 128) >> 8)
///   B = clamp((298·C + 516·D + 128) >> 8)
/// The coefficients are 256 × (255/219, 1.402·255/224, 0.344·255/224, 0.714·255/224,
/// 1.772·255/224) rounded to integers (the same integer form Microsoft documents in "Recommended
/// 8-Bit YUV Formats for Video Rendering", converting 8-bit YUV to RGB888). >> is an arithmetic
/// shift (floor division by 256).
raster::Rgba8 yuv_to_rgb(int y, int u, int v);

/// Converts `pixel_pairs` YUYV pairs (Y0 U Y1 V, 4 bytes) to 2 × `pixel_pairs` RGBA pixels (alpha
/// 255) with the formula of yuv_to_rgb(), in plain integer loops GCC vectorises. `src` and `dst`
/// must not overlap.
void yuyv_to_rgba_row(const uint8_t* __restrict src, uint8_t* __restrict dst, int pixel_pairs);

/// Converts a whole frame into `dst` (RGBA8888, width × height texels, row after row). The frame's
/// width must be even for YUYV. No allocation.
void video_frame_to_rgba(const VideoFrame& frame, std::span<raster::Rgba8> dst);

/// The same with the rows in the other order: the frame's top row becomes the last row of `dst`,
/// as a raster::Texture wants it (t = 0 is the bottom of the picture). No allocation.
void video_frame_to_rgba_bottom_up(const VideoFrame& frame, std::span<raster::Rgba8> dst);

/// The frame's mean luminance in [0, 1]: the mean of BT.601 luma over every pixel, for YUYV
/// straight from Y ((Y − 16) / 219, clamped), for RGB frames from 0.299 R + 0.587 G + 0.114 B
/// over 255. Sampled on every `step`-th pixel of every `step`-th row.
float video_frame_mean_luminance(const VideoFrame& frame, int step = 4);

/// Decodes one MJPEG (JPEG) frame into `rgb` (RGB24, width × height × 3 bytes, reused when it is
/// big enough), checking it first: it must start with SOI (FF D8), end with EOI (FF D9) after
/// trailing zero padding, decode with stb_image, and have the size `expected_width` ×
/// `expected_height` when those are non-zero. Truncated or garbage frames give an error that says
/// which check failed; `rgb` is then unchanged. (stb_image allocates its own output per frame;
/// this runs on the capture thread, not in the frame loop.)
Status decode_mjpeg(std::span<const uint8_t> jpeg, int expected_width, int expected_height,
                    std::vector<uint8_t>& rgb);

}  // namespace gazelight::platform
