#include "gazelight/platform/image_io.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <span>

#include "gazelight/platform/file_input.hpp"
#include "gazelight/platform/file_output.hpp"
#include "jpeg_structure.hpp"

namespace gazelight::platform {
namespace {

void append_to_vector(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* bytes = static_cast<const uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

/// Width and height from a PNG's IHDR or a JPEG's frame header, read directly: stb_image refuses
/// very large ones while probing and then reports "unknown image type".
bool header_size(std::string_view bytes, int& width, int& height) {
  const auto* b = reinterpret_cast<const uint8_t*>(bytes.data());
  const size_t n = bytes.size();
  auto be16 = [&](size_t at) { return static_cast<uint32_t>(b[at]) << 8 | b[at + 1]; };
  auto be32 = [&](size_t at) { return be16(at) << 16 | be16(at + 2); };
  static constexpr uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (n >= 24 && std::memcmp(b, kPngSignature, 8) == 0 && std::memcmp(b + 12, "IHDR", 4) == 0) {
    const uint32_t w = be32(16);
    const uint32_t h = be32(20);
    width = w > 0x7FFFFFFFu ? 0x7FFFFFFF : static_cast<int>(w);
    height = h > 0x7FFFFFFFu ? 0x7FFFFFFF : static_cast<int>(h);
    return true;
  }
  if (n >= 4 && b[0] == 0xFF && b[1] == 0xD8) {
    size_t at = 2;
    while (at + 4 <= n) {
      if (b[at] != 0xFF) return false;
      const uint8_t marker = b[at + 1];
      if (marker == 0xFF) {
        ++at;
        continue;
      }
      const bool frame =
          marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
      if (frame) {
        if (at + 9 > n) return false;
        height = static_cast<int>(be16(at + 5));
        width = static_cast<int>(be16(at + 7));
        return true;
      }
      at += 2 + be16(at + 2);
    }
  }
  return false;
}

}  // namespace

Result<ImageInfo> image_info_from_memory(std::string_view bytes, const std::string& name) {
  const std::span<const uint8_t> data(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  if (!detail::jpeg_huffman_tables_valid(data)) {
    return Error{name + ": not a readable image: bad JPEG Huffman table"};
  }
  ImageInfo info;
  if (!header_size(bytes, info.width, info.height)) {
    int channels = 0;
    if (bytes.size() > static_cast<size_t>(INT32_MAX) ||
        stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()),
                              &info.width, &info.height, &channels) == 0) {
      return Error{name + ": not a readable image: " + stbi_failure_reason()};
    }
  }
  if (info.width <= 0 || info.height <= 0) {
    return Error{name + ": the image header gives a size of " + std::to_string(info.width) + "x" +
                 std::to_string(info.height)};
  }
  if (info.width > kMaxImageSize || info.height > kMaxImageSize) {
    return Error{name + " is " + std::to_string(info.width) + "x" + std::to_string(info.height) +
                 "; the largest side accepted is " + std::to_string(kMaxImageSize)};
  }
  if (int64_t{info.width} * info.height > kMaxImagePixels) {
    return Error{name + " is " + std::to_string(info.width) + "x" + std::to_string(info.height) + " (" +
                 std::to_string(int64_t{info.width} * info.height / 1000000) +
                 " megapixels); the most accepted is " + std::to_string(kMaxImagePixels / 1000000) +
                 " megapixels"};
  }
  return info;
}

Result<ImageInfo> read_image_info(const std::string& path) {
  Result<std::string> bytes = read_file(path, "image", kMaxImageFileBytes);
  if (!bytes) return bytes.error();
  return image_info_from_memory(*bytes, path);
}

Result<RgbaImage> load_image(const std::string& path) {
  Result<std::string> bytes = read_file(path, "image", kMaxImageFileBytes);
  if (!bytes) return bytes.error();
  Result<ImageInfo> info = image_info_from_memory(*bytes, path);
  if (!info) return info.error();
  int width = 0;
  int height = 0;
  int channels = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes->data()), static_cast<int>(bytes->size()),
                            &width, &height, &channels, 4),
      stbi_image_free);
  if (!pixels) {
    return Error{path + ": cannot decode image: " + stbi_failure_reason()};
  }
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.rgba.assign(pixels.get(), pixels.get() + static_cast<size_t>(width) * height * 4);
  return image;
}

Status write_png(const std::string& path, int width, int height, std::span<const uint8_t> rgba) {
  if (width <= 0 || height <= 0 || rgba.size() != static_cast<size_t>(width) * height * 4) {
    return Error{path + ": internal error: PNG size does not match its pixel data"};
  }
  // Refused targets are refused before the encoding work.
  if (Result<OutputTarget> target = check_output_path(path); !target) return target.error();
  std::vector<uint8_t> encoded;
  if (stbi_write_png_to_func(append_to_vector, &encoded, width, height, 4, rgba.data(), width * 4) == 0) {
    return Error{path + ": PNG encoding failed"};
  }
  return write_output_file(path, encoded);
}

}  // namespace gazelight::platform
