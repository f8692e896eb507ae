// The SDL2 preview window, the module gazelight-display-sdl.so (display_window_module.hpp). Frames
// are kept in XRGB8888 (SDL's ARGB8888 in memory order B, G, R, X on little-endian machines) and
// converted into the window surface's format on present.
#include <SDL.h>

#include <csignal>
#include <string>

#include "display_window_module.hpp"
#include "gazelight/platform/display_pacer.hpp"
#include "gazelight/platform/display_sdl.hpp"

namespace gazelight::platform {
namespace {

std::string sdl_error() {
  const char* message = SDL_GetError();
  return message != nullptr && *message != '\0' ? message : "unknown SDL error";
}

class SdlWindowDisplay final : public DisplayBackend, public WindowInput {
 public:
  SdlWindowDisplay(SDL_Window* window, const DisplayRequest& request)
      : window_(window),
        frame_(request.width, request.height, raster::PixelFormat::kXrgb8888),
        pacer_(request.refresh_hz > 0.0 ? request.refresh_hz : 60.0) {
    info_.backend = "window";
    const char* driver = SDL_GetCurrentVideoDriver();
    info_.device = std::string("SDL2 ") + (driver != nullptr ? driver : "?") + " window";
    SDL_version version;
    SDL_GetVersion(&version);
    info_.driver = "SDL " + std::to_string(version.major) + "." + std::to_string(version.minor) + "." +
                   std::to_string(version.patch);
    info_.width = request.width;
    info_.height = request.height;
    info_.refresh_hz = request.refresh_hz > 0.0 ? request.refresh_hz : 60.0;
    info_.format = raster::PixelFormat::kXrgb8888;
    info_.buffering = Buffering::kSingleCopy;
    info_.vsync = VsyncSource::kTimerPacer;
    info_.notes.push_back(
        "a desktop compositor paces the window itself; presents follow a timer at the "
        "profile's refresh");
    info_.notes.push_back("drag with a mouse button held to look around (--tracker window)");
    frame_.clear(raster::Rgba8{0, 0, 0, 255});
  }

  ~SdlWindowDisplay() override {
    SDL_DestroyWindow(window_);
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
  }
  SdlWindowDisplay(const SdlWindowDisplay&) = delete;
  SdlWindowDisplay& operator=(const SdlWindowDisplay&) = delete;

  const DisplayInfo& info() const override { return info_; }
  raster::ColorView back_buffer() override { return frame_.view(); }

  Result<PresentResult> present() override { return present_at_parity(-1); }

  Result<PresentResult> present_at_parity(int parity) override {
    handle_events();
    SDL_Surface* surface = SDL_GetWindowSurface(window_);
    if (surface == nullptr) return Error{"window: no window surface: " + sdl_error()};
    const int width = surface->w < frame_.width() ? surface->w : frame_.width();
    const int height = surface->h < frame_.height() ? surface->h : frame_.height();
    if (SDL_MUSTLOCK(surface) && SDL_LockSurface(surface) != 0) {
      return Error{"window: cannot lock the window surface: " + sdl_error()};
    }
    const raster::ColorView frame = frame_.view();
    const int converted =
        SDL_ConvertPixels(width, height, SDL_PIXELFORMAT_ARGB8888, frame.pixels, frame.stride_bytes,
                          surface->format->format, surface->pixels, surface->pitch);
    if (SDL_MUSTLOCK(surface)) SDL_UnlockSurface(surface);
    if (converted != 0)
      return Error{"window: cannot convert the frame to the window's format: " + sdl_error()};
    if (SDL_UpdateWindowSurface(window_) != 0)
      return Error{"window: cannot update the window: " + sdl_error()};
    const PacerTick tick = pacer_.wait(parity);
    return PresentResult{tick.index, tick.deadline_ns};
  }

  WindowPointerMotion take_pointer_motion() override {
    handle_events();
    const WindowPointerMotion motion = motion_;
    motion_ = {};
    return motion;
  }

 private:
  void handle_events() {
    SDL_Event event;
    while (SDL_PollEvent(&event) != 0) {
      if (event.type == SDL_QUIT) {
        // Stop as Ctrl-C does: the run loop ends and everything is torn down normally.
        std::raise(SIGINT);
      } else if (event.type == SDL_MOUSEMOTION && event.motion.state != 0) {
        motion_.dx_px += event.motion.xrel;
        motion_.dy_px += event.motion.yrel;
      }
    }
  }

  SDL_Window* window_;
  DisplayInfo info_;
  raster::ColorBuffer frame_;
  RefreshPacer pacer_;
  WindowPointerMotion motion_;
};

Result<OpenedWindow> open_sdl_window(std::string_view spec, const DisplayRequest& request) {
  const std::string quoted = "--display '" + std::string(spec) + "': ";
  if (spec != "window") return Error{quoted + "the window takes no options; use --display window"};
  if (request.width <= 0 || request.height <= 0 || request.width > raster::kMaxTargetSize ||
      request.height > raster::kMaxTargetSize) {
    return Error{quoted + "frame size " + std::to_string(request.width) + "x" +
                 std::to_string(request.height) + " is outside 1.." + std::to_string(raster::kMaxTargetSize)};
  }
  // gazelight's own SIGINT/SIGTERM handling (display_restore.hpp, installed by the CLI) stays in
  // charge, not SDL's.
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
    return Error{quoted + "cannot start SDL video: " + sdl_error() +
                 " (is DISPLAY or WAYLAND_DISPLAY set to a running desktop or Xvfb?)"};
  }
  SDL_Window* window = SDL_CreateWindow("gazelight", SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED,
                                        request.width, request.height, SDL_WINDOW_SHOWN);
  if (window == nullptr) {
    const std::string why = sdl_error();
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    return Error{quoted + "cannot open a " + std::to_string(request.width) + "x" +
                 std::to_string(request.height) + " window: " + why};
  }
  auto display = std::make_unique<SdlWindowDisplay>(window, request);
  OpenedWindow opened;
  opened.input = display.get();
  opened.display = std::move(display);
  return opened;
}

}  // namespace
}  // namespace gazelight::platform

extern "C" __attribute__((visibility("default"))) const gazelight::platform::WindowModule*
gazelight_window_module() {
  static const gazelight::platform::WindowModule kModule{gazelight::platform::kWindowModuleVersion,
                                                         gazelight::platform::open_sdl_window};
  return &kModule;
}
