// PNG sink: the headless display. Its back buffer is XRGB8888, like a scan-out, so that eyes render
// in XRGB8888 and present by row copies; every Nth frame is converted to opaque RGBA and written.
#include <cstdio>
#include <filesystem>

#include "gazelight/platform/display_backends.hpp"
#include "gazelight/platform/display_convert.hpp"
#include "gazelight/platform/display_pacer.hpp"
#include "gazelight/platform/image_io.hpp"

namespace gazelight::platform {
namespace {

class PngSink final : public DisplayBackend {
 public:
  PngSink(const PngSinkOptions& options, const DisplayRequest& request)
      : options_(options),
        frame_(request.width, request.height, raster::PixelFormat::kXrgb8888),
        rgba_(request.width, request.height, raster::PixelFormat::kRgba8888) {
    info_.backend = "png";
    info_.device = options.directory;
    info_.width = request.width;
    info_.height = request.height;
    info_.refresh_hz = request.refresh_hz;
    info_.format = raster::PixelFormat::kXrgb8888;
    info_.buffering = Buffering::kOffscreen;
    info_.vsync = VsyncSource::kNone;
    info_.notes.push_back((options.every == 1 ? std::string("writing every frame")
                                              : "writing one frame in " + std::to_string(options.every)) +
                          " as " + options.directory + "/frame-NNNNNN.png");
    path_.reserve(options.directory.size() + 32);
  }

  const DisplayInfo& info() const override { return info_; }
  raster::ColorView back_buffer() override { return frame_.view(); }

  Result<PresentResult> present() override {
    const uint64_t index = presents_++;
    if (index % static_cast<uint64_t>(options_.every) == 0) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame-%06llu.png", static_cast<unsigned long long>(index));
      path_.assign(options_.directory);
      path_.append(name);
      blit(frame_.view(), rgba_.view(), 0, 0);  // alpha 255 everywhere
      if (Status s = write_png(path_, rgba_.width(), rgba_.height(), rgba_.bytes()); !s) return s.error();
    }
    return PresentResult{index, monotonic_ns()};
  }

 private:
  PngSinkOptions options_;
  DisplayInfo info_;
  raster::ColorBuffer frame_;
  raster::ColorBuffer rgba_;  // the written frame, converted from frame_
  std::string path_;
  uint64_t presents_ = 0;
};

}  // namespace

Result<std::unique_ptr<DisplayBackend>> open_png_sink(const PngSinkOptions& options,
                                                      const DisplayRequest& request) {
  if (request.width <= 0 || request.height <= 0 || request.width > raster::kMaxTargetSize ||
      request.height > raster::kMaxTargetSize) {
    return Error{"png sink " + options.directory + ": frame size " + std::to_string(request.width) + "x" +
                 std::to_string(request.height) + " is outside 1.." + std::to_string(raster::kMaxTargetSize)};
  }
  if (options.every < 1) return Error{"png sink " + options.directory + ": every must be at least 1"};
  std::error_code ec;
  std::filesystem::create_directories(options.directory, ec);
  if (ec || !std::filesystem::is_directory(options.directory)) {
    return Error{"png sink: cannot create directory " + options.directory + (ec ? ": " + ec.message() : "")};
  }
  return std::unique_ptr<DisplayBackend>(std::make_unique<PngSink>(options, request));
}

}  // namespace gazelight::platform
