// MJPEG frames (one JPEG image each) decoded with stb_image, after checks that catch truncated
// and garbage frames stb_image would otherwise decode into partial pictures.
#include <stb_image.h>

#include <cstring>
#include <memory>
#include <string>

#include "gazelight/platform/image_io.hpp"
#include "gazelight/platform/video_convert.hpp"
#include "jpeg_structure.hpp"

namespace gazelight::platform {

Status decode_mjpeg(std::span<const uint8_t> jpeg, int expected_width, int expected_height,
                    std::vector<uint8_t>& rgb) {
  // Drivers may report bytesused past the image: zero padding after EOI is allowed.
  size_t size = jpeg.size();
  while (size > 0 && jpeg[size - 1] == 0) --size;
  if (size < 4 || jpeg[0] != 0xFF || jpeg[1] != 0xD8) {
    return Error{"MJPEG frame of " + std::to_string(jpeg.size()) +
                 " bytes does not start with a JPEG SOI marker"};
  }
  if (jpeg[size - 2] != 0xFF || jpeg[size - 1] != 0xD9) {
    return Error{"MJPEG frame of " + std::to_string(jpeg.size()) +
                 " bytes is truncated (no EOI marker at the end)"};
  }
  if (size > static_cast<size_t>(INT32_MAX)) return Error{"MJPEG frame is larger than 2 GiB"};
  int width = 0;
  int height = 0;
  int channels = 0;
  if (!detail::jpeg_huffman_tables_valid(jpeg.first(size))) {
    return Error{"MJPEG frame of " + std::to_string(jpeg.size()) +
                 " bytes does not decode: bad Huffman table"};
  }
  // The header's size is checked before decoding: stb_image allocates and decodes whatever size
  // the header claims, so a garbage frame of a few bytes would otherwise cost up to gigabytes.
  if (!stbi_info_from_memory(jpeg.data(), static_cast<int>(size), &width, &height, &channels)) {
    return Error{"MJPEG frame of " + std::to_string(jpeg.size()) +
                 " bytes does not decode: " + stbi_failure_reason()};
  }
  if ((expected_width != 0 && width != expected_width) ||
      (expected_height != 0 && height != expected_height)) {
    return Error{"MJPEG frame is " + std::to_string(width) + "x" + std::to_string(height) +
                 ", the stream is " + std::to_string(expected_width) + "x" + std::to_string(expected_height)};
  }
  if (width > kMaxImageSize || height > kMaxImageSize) {
    return Error{"MJPEG frame is " + std::to_string(width) + "x" + std::to_string(height) +
                 "; the largest side accepted is " + std::to_string(kMaxImageSize)};
  }
  const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(jpeg.data(), static_cast<int>(size), &width, &height, &channels, 3),
      stbi_image_free);
  if (!pixels) {
    return Error{"MJPEG frame of " + std::to_string(jpeg.size()) +
                 " bytes does not decode: " + stbi_failure_reason()};
  }
  if ((expected_width != 0 && width != expected_width) ||
      (expected_height != 0 && height != expected_height)) {
    return Error{"MJPEG frame is " + std::to_string(width) + "x" + std::to_string(height) +
                 ", the stream is " + std::to_string(expected_width) + "x" + std::to_string(expected_height)};
  }
  const size_t bytes = static_cast<size_t>(width) * static_cast<size_t>(height) * 3;
  if (rgb.size() < bytes) rgb.resize(bytes);
  std::memcpy(rgb.data(), pixels.get(), bytes);
  return {};
}

}  // namespace gazelight::platform
