// Eye-parallel rendering: both eyes of a stereo frame, each with its own FrameLoop (FrameLoop keeps
// per-frame scratch, so one instance per thread) and its own colour and depth memory in pages no
// other eye touches (two threads writing one side-by-side buffer were measured to gain nothing:
// ../shared/design/performance-notes.md). The caller composes the eyes into its scan-out afterwards.
//
// `threads` is the total number of render threads. With one, both eyes render on the calling
// thread, left then right. With two or more, the right eye has a persistent worker thread and the
// left eye renders on the calling thread meanwhile, and each eye's loop fills its tiles on its share
// of the threads (FrameLoop::set_render_threads(): the left eye gets (threads + 1) / 2, the right
// threads / 2). After create() nothing allocates and nothing throws; render() returns when both
// eyes are finished.
#pragma once

#include <array>
#include <memory>
#include <semaphore>
#include <string>
#include <thread>

#include "gazelight/core/result.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/hmd/camera.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::engine {

/// Where one eye's time went in the last render(), in milliseconds.
struct EyeTimings {
  /// The scene-graph update at the frame's time (the eye's part of "pose").
  double update_ms = 0.0;
  FrameTimings frame;
};

/// The pixel format the eyes render in for a display (or sink) of `display_format`: XRGB8888 for
/// every format. For XRGB8888 scan-outs the present is then a row copy; for RGBA8888 displays and the
/// PNG sink the RGB channels are the same bits an RGBA8888 render gives (blending reads only the
/// source alpha, tests/engine/eye_workers_test.cpp checks it on every scene) without the per-pixel
/// alpha work. RGB565 displays also get XRGB8888 eyes, converted at present: rendering in RGB565
/// would blend against the 5/6-bit destination and so change the colours, not only round them.
/// (One place for this choice, so that `gazelight run` and `gazelight bench` render the same.)
constexpr raster::PixelFormat eye_format_for_display([[maybe_unused]] raster::PixelFormat display_format) {
  return raster::PixelFormat::kXrgb8888;
}

/// Colour (XRGB8888 unless asked otherwise) and depth memory of one eye, each starting on a page
/// boundary and padded to whole pages.
class EyeBuffers {
 public:
  static Result<std::unique_ptr<EyeBuffers>> create(
      int width, int height, raster::PixelFormat format = raster::PixelFormat::kXrgb8888);
  ~EyeBuffers();
  EyeBuffers(const EyeBuffers&) = delete;
  EyeBuffers& operator=(const EyeBuffers&) = delete;

  raster::RenderTarget target() const { return {color_, depth_}; }
  const raster::ColorView& color() const { return color_; }
  raster::PixelRect viewport() const { return {0, 0, color_.width, color_.height}; }

 private:
  EyeBuffers(raster::ColorView color, raster::DepthView depth) : color_(color), depth_(depth) {}
  raster::ColorView color_;
  raster::DepthView depth_;
};

class EyeWorkers {
 public:
  /// The two eyes' loops (index 0 left, 1 right; independent instances of the same scene) and
  /// buffers of eye_width × eye_height in `format` (eye_format_for_display() of the display's).
  /// `threads` (render threads in total) is 1 .. 2 · raster::kMaxRenderThreads.
  static Result<std::unique_ptr<EyeWorkers>> create(
      std::array<std::unique_ptr<FrameLoop>, 2> loops, int eye_width, int eye_height, int threads,
      raster::PixelFormat format = raster::PixelFormat::kXrgb8888);
  /// Loads `scene_path` once per eye.
  static Result<std::unique_ptr<EyeWorkers>> load(
      const std::string& scene_path, int eye_width, int eye_height, int threads,
      raster::PixelFormat format = raster::PixelFormat::kXrgb8888);
  /// Stops and joins the worker.
  ~EyeWorkers();
  EyeWorkers(const EyeWorkers&) = delete;
  EyeWorkers& operator=(const EyeWorkers&) = delete;

  /// Renders both eyes at scene time `t`: each eye's loop runs update(t) and render_eye() with its
  /// camera into its own buffers. Returns when both eyes are done.
  void render(double t, const hmd::Camera& left, const hmd::Camera& right);
  /// Renders eye `eye` (0 left, 1 right) alone at scene time `t` on the calling thread (and its
  /// tile threads), e.g. one eye per refresh of frame-sequential output, each with its own late pose.
  void render_single(int eye, double t, const hmd::Camera& camera);

  /// Render threads in total (the eye worker and every tile worker counted, the caller too).
  int threads() const { return threads_; }
  FrameLoop& loop(int eye) { return *eyes_[static_cast<size_t>(eye)].loop; }
  const raster::ColorView& color(int eye) const { return eyes_[static_cast<size_t>(eye)].buffers->color(); }
  /// Timings of eye `eye` in the last render().
  const EyeTimings& timings(int eye) const { return eyes_[static_cast<size_t>(eye)].timings; }

 private:
  struct Eye {
    std::unique_ptr<FrameLoop> loop;
    std::unique_ptr<EyeBuffers> buffers;
    hmd::Camera camera;
    EyeTimings timings;
  };
  EyeWorkers() = default;
  void render_one(Eye& eye);
  void worker_main();

  std::array<Eye, 2> eyes_;
  double t_ = 0.0;
  int threads_ = 1;
  std::thread worker_;
  std::binary_semaphore start_{0};
  std::binary_semaphore done_{0};
  bool stopping_ = false;
};

}  // namespace gazelight::engine
