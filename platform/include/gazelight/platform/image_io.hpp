// Image files: decoding PNG/JPEG (stb_image) and writing PNG atomically.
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

/// Decodes a PNG, JPEG, BMP or TGA file into RGBA. Errors name the file and stb_image's reason.
Result<RgbaImage> load_image(const std::string& path);

/// Writes RGBA rows as a PNG file. The file appears complete or not at all: it is written to a
/// temporary file in the same directory and renamed over `path`.
Status write_png(const std::string& path, int width, int height, std::span<const uint8_t> rgba);

/// Writes `contents` to `path` atomically (temporary file + rename), for text outputs.
Status write_file_atomically(const std::string& path, std::span<const uint8_t> contents);

/// write_file_atomically() for text: a report, a latency table, a JSON document.
Status write_text_atomically(const std::string& path, std::string_view text);

}  // namespace gazelight::platform
