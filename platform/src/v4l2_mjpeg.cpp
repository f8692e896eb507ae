// MJPEG frames (one JPEG image each) decoded with stb_image, after checks that catch truncated
// and garbage frames stb_image would otherwise decode into partial pictures.
#include <stb_image.h>

#include <cstring>
#include <memory>
#include <string>

#include "gazelight/platform/image_io.hpp"
#include "gazelight/platform/video_convert.hpp"

namespace gazelight::platform {

namespace {

/// True when every Huffman table (DHT segment) of the JPEG is a valid prefix code and every scan
/// (SOS) uses only tables defined before it. Debian's stb_image (2.27) accepts both faults and then
/// aborts on an assertion in stbi__jpeg_huff_decode() or reads through an empty table (SEGV), which
/// would end the whole process on one bad frame.
bool huffman_tables_valid(std::span<const uint8_t> jpeg) {
  bool defined[2][4] = {};  // [class: 0 DC, 1 AC][table id]
  size_t at = 2;            // after SOI
  while (at + 4 <= jpeg.size()) {
    if (jpeg[at] != 0xFF) {
      ++at;  // entropy-coded data or fill: look for the next marker
      continue;
    }
    const uint8_t marker = jpeg[at + 1];
    if (marker == 0xFF || marker == 0x00 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
      ++at;  // fill byte, stuffed zero, restart marker or TEM: no length follows
      continue;
    }
    if (marker == 0xD9) break;  // EOI
    const size_t length = static_cast<size_t>(jpeg[at + 2]) << 8 | jpeg[at + 3];
    if (length < 2 || at + 2 + length > jpeg.size()) return true;  // stb_image reports it
    if (marker == 0xC4) {
      size_t table = at + 4;
      const size_t end = at + 2 + length;
      while (table + 17 <= end) {
        if ((jpeg[table] >> 4) > 1 || (jpeg[table] & 0x0F) > 3) return false;
        defined[jpeg[table] >> 4][jpeg[table] & 0x0F] = true;
        uint32_t code = 0;
        size_t symbols = 0;
        for (int bits = 1; bits <= 16; ++bits) {
          const uint32_t count = jpeg[table + static_cast<size_t>(bits)];
          code += count;
          symbols += count;
          if (code > (1u << bits)) return false;
          code <<= 1;
        }
        table += 17 + symbols;
      }
    } else if (marker == 0xDA) {
      // Ns, Ns × (component, DC table << 4 | AC table), Ss, Se, Ah/Al.
      const size_t components = jpeg[at + 4];
      if (length < 6 + 2 * components) return true;  // stb_image reports it
      const uint8_t spectral_start = jpeg[at + 5 + 2 * components];
      const uint8_t spectral_end = jpeg[at + 6 + 2 * components];
      for (size_t i = 0; i < components; ++i) {
        const uint8_t tables = jpeg[at + 6 + 2 * i];
        if (spectral_start == 0 && ((tables >> 4) > 3 || !defined[0][tables >> 4])) return false;
        if (spectral_end > 0 && ((tables & 0x0F) > 3 || !defined[1][tables & 0x0F])) return false;
      }
    }
    at += 2 + length;
  }
  return true;
}

}  // namespace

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
  if (!huffman_tables_valid(jpeg.first(size))) {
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
