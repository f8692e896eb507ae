#include "gazelight/engine/eye_workers.hpp"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <system_error>

#include <unistd.h>

#include "gazelight/scene/scene_file.hpp"

namespace gazelight::engine {
namespace {

size_t page_size() {
  const long size = sysconf(_SC_PAGESIZE);
  return size > 0 ? static_cast<size_t>(size) : 4096;
}

size_t whole_pages(size_t bytes) {
  const size_t page = page_size();
  return (bytes + page - 1) / page * page;
}

}  // namespace

Result<std::unique_ptr<EyeBuffers>> EyeBuffers::create(int width, int height, raster::PixelFormat format) {
  if (width <= 0 || height <= 0 || width > 4096 || height > 4096) {
    return Error{"eye buffers: " + std::to_string(width) + "x" + std::to_string(height) +
                 " is not a valid eye size (1..4096 pixels each way)"};
  }
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
  // Whole pages each, so neither buffer shares a page with anything another thread writes.
  const auto bytes_per_pixel = static_cast<size_t>(raster::bytes_per_pixel(format));
  void* color = std::aligned_alloc(page_size(), whole_pages(pixels * bytes_per_pixel));
  void* depth = std::aligned_alloc(page_size(), whole_pages(pixels * sizeof(uint32_t)));
  if (color == nullptr || depth == nullptr) {
    std::free(color);
    std::free(depth);
    return Error{"eye buffers: out of memory for " + std::to_string(width) + "x" + std::to_string(height)};
  }
  std::memset(color, 0, pixels * bytes_per_pixel);
  std::memset(depth, 0xff, pixels * sizeof(uint32_t));
  const raster::ColorView color_view{static_cast<uint8_t*>(color), width, height,
                                     width * raster::bytes_per_pixel(format), format};
  const raster::DepthView depth_view{static_cast<uint32_t*>(depth), width, height, width};
  return std::unique_ptr<EyeBuffers>(new EyeBuffers(color_view, depth_view));
}

EyeBuffers::~EyeBuffers() {
  std::free(color_.pixels);
  std::free(depth_.values);
}

Result<std::unique_ptr<EyeWorkers>> EyeWorkers::create(std::array<std::unique_ptr<FrameLoop>, 2> loops,
                                                       int eye_width, int eye_height, int threads,
                                                       raster::PixelFormat format) {
  if (threads < 1 || threads > 2 * raster::kMaxRenderThreads) {
    return Error{"eye workers: " + std::to_string(threads) + " threads requested; 1.." +
                 std::to_string(2 * raster::kMaxRenderThreads)};
  }
  if (loops[0] == nullptr || loops[1] == nullptr)
    return Error{"eye workers: each eye needs its own frame loop"};
  std::unique_ptr<EyeWorkers> workers(new EyeWorkers());
  for (size_t i = 0; i < 2; ++i) {
    Result<std::unique_ptr<EyeBuffers>> buffers = EyeBuffers::create(eye_width, eye_height, format);
    if (!buffers.ok()) return buffers.error();
    workers->eyes_[i].loop = std::move(loops[i]);
    workers->eyes_[i].buffers = std::move(buffers.value());
  }
  // One thread renders both eyes in turn; more split between the eyes, which then run in parallel
  // (the left eye's share includes the calling thread, the right eye's its eye worker), and each
  // eye's thread may help the other eye's renderer (one helper slot).
  const int left_threads = threads == 1 ? 1 : (threads + 1) / 2;
  const int right_threads = threads == 1 ? 1 : threads / 2;
  const int helpers = threads == 1 ? 0 : 1;
  for (size_t i = 0; i < 2; ++i) {
    FrameLoop& loop = *workers->eyes_[i].loop;
    Status status = loop.set_render_threads(i == 0 ? left_threads : right_threads, helpers);
    if (!status.ok()) return Error{"eye workers: eye " + std::to_string(i) + ": " + status.error().message};
    loop.tile_renderer().set_publish_signal(&workers->signals_[i].wake);
    // With one thread nobody shares an eye's tiles, and binning only costs: the fill re-enters once
    // per tile a triangle touches (docs/performance.md, "What matters for speed"). Draw
    // immediately; the frames are the same bits.
    loop.set_tile_binning(threads >= 2);
  }
  workers->threads_ = threads;
  if (threads >= 2) {
    try {
      workers->worker_ = std::thread([w = workers.get()] { w->worker_main(); });
    } catch (const std::system_error& e) {
      return Error{std::string("eye workers: cannot start the right eye's thread: ") + e.what()};
    }
  }
  return workers;
}

Result<std::array<std::unique_ptr<FrameLoop>, 2>> load_eye_loops(const std::string& scene_path) {
  // The file is read once and its scene shared: each eye's loop keeps only its per-frame state.
  Result<scene::SceneFile> file = scene::load_scene_file(scene_path);
  if (!file.ok()) return file.error();
  const auto scene = std::make_shared<scene::Scene>(std::move(file.value().scene));
  std::array<std::unique_ptr<FrameLoop>, 2> loops;
  for (std::unique_ptr<FrameLoop>& loop : loops) {
    Result<std::unique_ptr<FrameLoop>> created = FrameLoop::create(scene, file.value().graph);
    if (!created.ok()) return created.error();
    loop = std::move(created.value());
  }
  return loops;
}

Result<std::unique_ptr<EyeWorkers>> EyeWorkers::load(const std::string& scene_path, int eye_width,
                                                     int eye_height, int threads,
                                                     raster::PixelFormat format) {
  Result<std::array<std::unique_ptr<FrameLoop>, 2>> loops = load_eye_loops(scene_path);
  if (!loops.ok()) return loops.error();
  return create(std::move(loops.value()), eye_width, eye_height, threads, format);
}

EyeWorkers::~EyeWorkers() {
  if (worker_.joinable()) {
    stopping_ = true;
    start_.release();
    worker_.join();
  }
}

void EyeWorkers::render_one(Eye& eye) {
  using Clock = std::chrono::steady_clock;
  eye.timings = EyeTimings{};
  const Clock::time_point start = Clock::now();
  eye.loop->update(t_);
  eye.timings.update_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  if (eye.display_in_display) {
    eye.display_in_display->render(*eye.loop, eye.camera, eye.buffers->target(), eye.buffers->viewport(),
                                   &eye.timings.frame, &eye.timings.draws);
  } else if (eye.foveated) {
    eye.foveated->render(*eye.loop, eye.camera, eye.buffers->target(), eye.buffers->viewport(),
                         &eye.timings.frame, &eye.timings.draws);
  } else {
    eye.loop->render_eye(eye.camera, eye.buffers->target(), eye.buffers->viewport(), &eye.timings.frame,
                         &eye.timings.draws);
  }
}

Status EyeWorkers::set_display_in_display(const std::optional<DisplayInDisplaySettings>& settings) {
  if (settings && eyes_[0].foveated) return Error{"display-in-display eyes are not foveated as well"};
  for (Eye& eye : eyes_) {
    eye.display_in_display = settings ? std::make_unique<DisplayInDisplayEye>(*settings) : nullptr;
  }
  return {};
}

Status EyeWorkers::set_foveation(const std::optional<FoveationSettings>& settings) {
  std::array<std::unique_ptr<FoveatedEye>, 2> foveated;
  if (settings && eyes_[0].display_in_display) {
    return Error{"a display-in-display HMD has its inset display instead of a foveated one"};
  }
  if (settings) {
    for (size_t i = 0; i < eyes_.size(); ++i) {
      const raster::ColorView& color = eyes_[i].buffers->color();
      Result<std::unique_ptr<FoveatedEye>> eye =
          FoveatedEye::create(color.width, color.height, color.format, *settings);
      if (!eye) return eye.error();
      foveated[i] = std::move(eye.value());
    }
  }
  for (size_t i = 0; i < eyes_.size(); ++i) eyes_[i].foveated = std::move(foveated[i]);
  return {};
}

void EyeWorkers::finish_eye(int eye) {
  EyeSignal& signal = signals_[static_cast<size_t>(eye)];
  signal.done_frame.store(frame_, std::memory_order_release);
  signal.wake.fetch_add(1, std::memory_order_release);
  signal.wake.notify_all();
}

void EyeWorkers::help_until_done(int eye) {
  EyeSignal& signal = signals_[static_cast<size_t>(eye)];
  raster::TileRenderer& tiles = eyes_[static_cast<size_t>(eye)].loop->tile_renderer();
  for (;;) {
    // Read `wake` before looking: a publish or finish after this makes the wait return at once.
    const uint32_t seen = signal.wake.load(std::memory_order_acquire);
    if (signal.done_frame.load(std::memory_order_acquire) == frame_) return;
    tiles.help_fill(0);
    signal.wake.wait(seen, std::memory_order_acquire);
  }
}

void EyeWorkers::worker_main() {
  for (;;) {
    start_.acquire();  // orders the caller's writes (time, cameras, frame_, job) before our reads
    if (stopping_) return;
    if (single_eye_ < 0) {
      render_one(eyes_[1]);
      finish_eye(1);
      help_until_done(0);
    } else {
      help_until_done(single_eye_);
    }
    done_.release();
  }
}

void EyeWorkers::render_single(int eye, double t, const hmd::Camera& camera) {
  t_ = t;
  Eye& one = eyes_[static_cast<size_t>(eye)];
  one.camera = camera;
  ++frame_;
  if (worker_.joinable()) {
    single_eye_ = eye;
    start_.release();
    render_one(one);
    finish_eye(eye);
    done_.acquire();
  } else {
    render_one(one);
  }
}

void EyeWorkers::render(double t, const hmd::Camera& left, const hmd::Camera& right) {
  t_ = t;
  eyes_[0].camera = left;
  eyes_[1].camera = right;
  ++frame_;
  if (worker_.joinable()) {
    single_eye_ = -1;
    start_.release();  // the semaphore orders the writes above before the worker reads them
    render_one(eyes_[0]);
    finish_eye(0);
    help_until_done(1);
    done_.acquire();
  } else {
    render_one(eyes_[0]);
    render_one(eyes_[1]);
  }
}

uint64_t EyeWorkers::tiles_stolen(int eye) const {
  return eyes_[static_cast<size_t>(eye)].loop->tile_renderer().helped_tiles();
}

Status EyeWorkers::set_right_eye_tiles_all_stolen(bool enabled) {
  if (threads_ < 2) {
    return Error{"eye workers: stealing the right eye's tiles needs 2 threads or more; this has " +
                 std::to_string(threads_)};
  }
  return eyes_[1].loop->tile_renderer().set_fill_by_helpers_only(enabled);
}

}  // namespace gazelight::engine
