#include "gazelight/platform/image_io.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace gazelight::platform {
namespace {

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};

void append_to_vector(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* bytes = static_cast<const uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

Result<RgbaImage> load_image(const std::string& path) {
  std::unique_ptr<FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    return Error{path + ": cannot open image: " + std::strerror(errno)};
  }
  int width = 0;
  int height = 0;
  int channels = 0;
  if (stbi_info_from_file(file.get(), &width, &height, &channels) == 0) {
    return Error{path + ": not a readable image: " + stbi_failure_reason()};
  }
  if (width <= 0 || height <= 0 || width > kMaxImageSize || height > kMaxImageSize) {
    return Error{path + ": image size " + std::to_string(width) + "x" + std::to_string(height) +
                 " is outside 1.." + std::to_string(kMaxImageSize)};
  }
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_file(file.get(), &width, &height, &channels, 4), stbi_image_free);
  if (!pixels) {
    return Error{path + ": cannot decode image: " + stbi_failure_reason()};
  }
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.rgba.assign(pixels.get(), pixels.get() + static_cast<size_t>(width) * height * 4);
  return image;
}

Status write_file_atomically(const std::string& path, std::span<const uint8_t> contents) {
  // Same directory as the target so rename() is atomic (one file system).
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::unique_ptr<FILE, FileCloser> file(std::fopen(temporary.c_str(), "wb"));
    if (!file) {
      return Error{path + ": cannot create file: " + std::strerror(errno)};
    }
    const bool written = std::fwrite(contents.data(), 1, contents.size(), file.get()) == contents.size();
    const bool flushed = std::fflush(file.get()) == 0;
    if (!written || !flushed) {
      const std::string reason = std::strerror(errno);
      file.reset();
      std::remove(temporary.c_str());
      return Error{path + ": cannot write file: " + reason};
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::remove(temporary.c_str());
    return Error{path + ": cannot rename temporary file into place: " + ec.message()};
  }
  return {};
}

Status write_png(const std::string& path, int width, int height, std::span<const uint8_t> rgba) {
  if (width <= 0 || height <= 0 || rgba.size() != static_cast<size_t>(width) * height * 4) {
    return Error{path + ": internal error: PNG size does not match its pixel data"};
  }
  std::vector<uint8_t> encoded;
  if (stbi_write_png_to_func(append_to_vector, &encoded, width, height, 4, rgba.data(), width * 4) == 0) {
    return Error{path + ": PNG encoding failed"};
  }
  return write_file_atomically(path, encoded);
}

Status write_text_atomically(const std::string& path, std::string_view text) {
  return write_file_atomically(path, {reinterpret_cast<const uint8_t*>(text.data()), text.size()});
}

}  // namespace gazelight::platform
