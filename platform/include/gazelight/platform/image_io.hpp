// Image files: decoding PNG/JPEG (stb_image) and writing PNG (file_output.hpp).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gazelight/core/result.hpp"

namespace gazelight::platform {

/// A decoded 8-bit RGBA image, rows top to bottom.
struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // width × height × 4 bytes
};

/// Largest width or height accepted when decoding (larger files are refused, not allocated).
inline constexpr int kMaxImageSize = 16384;
/// Largest pixel count accepted (8192 × 8192): decoding one takes about three times its RGBA
/// size at the peak (the decoder's buffer, its conversion and the copy returned), so 768 MB.
inline constexpr int64_t kMaxImagePixels = int64_t{8192} * 8192;

/// Width and height from an image file's header.
struct ImageInfo {
  int width = 0;
  int height = 0;
};

/// The size an image file's header gives (PNG, JPEG, BMP, TGA), checked against kMaxImageSize
/// ("<name> is 100000x100000; the largest side accepted is 16384") and kMaxImagePixels. Nothing is
/// decoded.
Result<ImageInfo> image_info_from_memory(std::string_view bytes, const std::string& name);

/// image_info_from_memory() of file `path` (read with the image limit of file_input.hpp).
Result<ImageInfo> read_image_info(const std::string& path);

/// Decodes a PNG, JPEG, BMP or TGA file (at most kMaxImageFileBytes, file_input.hpp) into RGBA,
/// after checking its size from the header. Errors name the file and the reason.
Result<RgbaImage> load_image(const std::string& path);

/// Writes RGBA rows as a PNG file by the rules of write_output_file() (file_output.hpp): a regular
/// file appears complete or not at all (temporary file + rename); /dev/stdout or a FIFO is written
/// straight through; an input being read is refused.
Status write_png(const std::string& path, int width, int height, std::span<const uint8_t> rgba);

}  // namespace gazelight::platform
