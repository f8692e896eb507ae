// Eye-parallel rendering: both eyes of a stereo frame, each with its own FrameLoop (FrameLoop keeps
// per-frame scratch, so one instance per thread) and its own colour and depth memory in pages no
// other eye touches (two threads writing one shared side-by-side buffer gain nothing). The caller
// composes the eyes into its scan-out afterwards.
//
// `threads` is the total number of render threads. With one, both eyes render on the calling
// thread, left then right. With two or more, the right eye has a persistent worker thread and the
// left eye renders on the calling thread meanwhile, and each eye's loop fills its tiles on its share
// of the threads (FrameLoop::set_render_threads(): the left eye gets (threads + 1) / 2, the right
// threads / 2).
//
// The split is balanced at run time: an eye's thread that has finished its own eye does not wait
// idle but takes the other eye's unclaimed tiles (raster::TileRenderer::help_fill(), the same atomic
// tile counter the owner's threads use) until that eye is done too, blocking on an atomic wait
// (futex) whenever the other eye has no tiles open. So two cores of unequal speed (big.LITTLE, or
// virtual CPUs on busier hosts) finish a frame together as long as the slower eye is still filling
// tiles; its serial part (update, controllers, lighting, vertex stage, binning) is not shared.
// render_single() lets the worker fill tiles of the one eye the same way. Which thread fills a tile
// does not change its bits. After create() nothing allocates and nothing throws; render() returns
// when both eyes are finished.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <semaphore>
#include <string>
#include <thread>

#include "gazelight/core/result.hpp"
#include "gazelight/engine/display_in_display_eye.hpp"
#include "gazelight/engine/foveated_eye.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/hmd/camera.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::engine {

/// Where one eye's time went in the last render(), in milliseconds.
struct EyeTimings {
  /// The scene-graph update at the frame's time (the eye's part of "pose").
  double update_ms = 0.0;
  FrameTimings frame;
  /// What the eye's passes drew: triangles submitted, rasterized, fragments written.
  raster::DrawStats draws;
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

/// The two eyes' frame loops of the scene file `scene_path` (index 0 left, 1 right), read and
/// parsed once: both loops draw one shared scene, each with its own per-frame state.
Result<std::array<std::unique_ptr<FrameLoop>, 2>> load_eye_loops(const std::string& scene_path);

class EyeWorkers {
 public:
  /// The two eyes' loops (index 0 left, 1 right; each with its own per-frame state) and
  /// buffers of eye_width × eye_height in `format` (eye_format_for_display() of the display's).
  /// `threads` (render threads in total) is 1 .. 2 · raster::kMaxRenderThreads.
  static Result<std::unique_ptr<EyeWorkers>> create(
      std::array<std::unique_ptr<FrameLoop>, 2> loops, int eye_width, int eye_height, int threads,
      raster::PixelFormat format = raster::PixelFormat::kXrgb8888);
  /// create() with load_eye_loops(scene_path).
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
  /// tile threads; with two threads or more the eye worker helps fill its tiles), e.g. one eye per
  /// refresh of frame-sequential output, each with its own late pose.
  void render_single(int eye, double t, const hmd::Camera& camera);

  /// Foveated rendering of both eyes (foveated_eye.hpp) with these settings; empty: full resolution.
  /// Allocates: not for the frame loop. Fails for eye formats it cannot blend.
  Status set_foveation(const std::optional<FoveationSettings>& settings);
  /// Display-in-display eyes (display_in_display_eye.hpp: an inset view above a wide one in each
  /// eye's buffer) with these fields; empty: one view per eye. Not with foveation.
  Status set_display_in_display(const std::optional<DisplayInDisplaySettings>& settings);
  /// Eye `eye`'s foveated renderer, or null.
  const FoveatedEye* foveated(int eye) const { return eyes_[static_cast<size_t>(eye)].foveated.get(); }

  /// Render threads in total (the eye worker and every tile worker counted, the caller too).
  int threads() const { return threads_; }
  FrameLoop& loop(int eye) { return *eyes_[static_cast<size_t>(eye)].loop; }
  const raster::ColorView& color(int eye) const { return eyes_[static_cast<size_t>(eye)].buffers->color(); }
  /// Timings of eye `eye` in the last render().
  const EyeTimings& timings(int eye) const { return eyes_[static_cast<size_t>(eye)].timings; }
  /// Tiles of eye `eye` filled by the other eye's thread so far (0 with one thread).
  uint64_t tiles_stolen(int eye) const;

  /// Test hook: when on, the right eye's own threads fill none of its tiles, so every one is stolen
  /// (by the left eye's thread in render(), by the worker in render_single(1)) and a test can check
  /// that stolen tiles give the same bits. Needs two threads or more (an error otherwise).
  Status set_right_eye_tiles_all_stolen(bool enabled);

 private:
  struct Eye {
    std::unique_ptr<FrameLoop> loop;
    std::unique_ptr<EyeBuffers> buffers;
    std::unique_ptr<FoveatedEye> foveated;                    // set: foveated rendering
    std::unique_ptr<DisplayInDisplayEye> display_in_display;  // set: two views per eye
    hmd::Camera camera;
    EyeTimings timings;
  };
  // What an eye's helpers wait on, a cache line per eye: `wake` changes whenever the eye opens tiles
  // to helpers (its TileRenderer's publish signal) and when it is done (done_frame = frame_).
  struct alignas(64) EyeSignal {
    std::atomic<uint32_t> wake{0};
    std::atomic<uint64_t> done_frame{0};
  };
  EyeWorkers() = default;
  void render_one(Eye& eye);
  // Tells eye `eye`'s helpers that it is done for this frame.
  void finish_eye(int eye);
  // Fills tiles of eye `eye` whenever it opens some, until it is done.
  void help_until_done(int eye);
  void worker_main();

  std::array<Eye, 2> eyes_;
  std::array<EyeSignal, 2> signals_;
  double t_ = 0.0;
  uint64_t frame_ = 0;
  // The worker's job: −1 renders the right eye and then helps the left; 0 or 1 helps only that eye
  // (render_single()).
  int single_eye_ = -1;
  int threads_ = 1;
  std::thread worker_;
  std::binary_semaphore start_{0};
  std::binary_semaphore done_{0};
  bool stopping_ = false;
};

}  // namespace gazelight::engine
