// Taking a 640x480 captured frame into an RGBA texture, ns per frame: YUYV (integer BT.601
// conversion), RGB24 repacking, MJPEG decoding (stb_image), and a plain memcpy of the YUYV
// bytes as the reference (the capture thread's one copy; a frame cannot cost less than this); and a
// live scene texture's whole per-frame update (convert bottom row first + luminance + brightness).
// Run pinned: taskset -c 1 build/release/bench/video_bench
#include <benchmark/benchmark.h>
#include <stb_image_write.h>

#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/engine/video_texture.hpp"
#include "gazelight/platform/video_convert.hpp"
#include "gazelight/scene/scene_loader.hpp"

namespace gazelight::platform {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

VideoFrame camera_like_frame(VideoPixelFormat format) {
  VideoFrame frame;
  frame.format = format;
  frame.width = kWidth;
  frame.height = kHeight;
  frame.stride = kWidth * video_bytes_per_pixel(format);
  frame.index = 1;
  frame.bytes.resize(static_cast<size_t>(frame.stride) * kHeight);
  std::mt19937 random(3);
  for (uint8_t& b : frame.bytes) b = static_cast<uint8_t>(random());
  return frame;
}

// One captured frame of `format` converted into the texture, per iteration.
void BM_FrameToTexture(benchmark::State& state, VideoPixelFormat format) {
  const VideoFrame frame = camera_like_frame(format);
  std::vector<raster::Rgba8> texture(static_cast<size_t>(kWidth) * kHeight);
  for (auto _ : state) {
    video_frame_to_rgba(frame, texture);
    benchmark::DoNotOptimize(texture.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_FrameToTexture, yuyv, VideoPixelFormat::kYuyv);
BENCHMARK_CAPTURE(BM_FrameToTexture, rgb24, VideoPixelFormat::kRgb24);

void BM_YuyvFrameMemcpyReference(benchmark::State& state) {
  const VideoFrame frame = camera_like_frame(VideoPixelFormat::kYuyv);
  std::vector<uint8_t> copy(frame.bytes.size());
  for (auto _ : state) {
    std::memcpy(copy.data(), frame.bytes.data(), copy.size());
    benchmark::DoNotOptimize(copy.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_YuyvFrameMemcpyReference);

void BM_FrameMeanLuminance(benchmark::State& state) {
  const VideoFrame frame = camera_like_frame(VideoPixelFormat::kYuyv);
  for (auto _ : state) benchmark::DoNotOptimize(video_frame_mean_luminance(frame));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FrameMeanLuminance);

void BM_MjpegFrameDecode(benchmark::State& state) {
  // A smooth picture (as a camera gives) compressed at quality 80.
  std::vector<uint8_t> rgb(static_cast<size_t>(kWidth) * kHeight * 3);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      uint8_t* p = &rgb[static_cast<size_t>(y * kWidth + x) * 3];
      p[0] = static_cast<uint8_t>(x * 255 / kWidth);
      p[1] = static_cast<uint8_t>(y * 255 / kHeight);
      p[2] = static_cast<uint8_t>((x + y) & 0xFF);
    }
  }
  std::vector<uint8_t> jpeg;
  stbi_write_jpg_to_func(
      [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
      },
      &jpeg, kWidth, kHeight, 3, rgb.data(), 80);
  std::vector<uint8_t> decoded;
  for (auto _ : state) {
    if (!decode_mjpeg(jpeg, kWidth, kHeight, decoded).ok()) state.SkipWithError("decode failed");
    benchmark::DoNotOptimize(decoded.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["jpeg_bytes"] = static_cast<double>(jpeg.size());
}
BENCHMARK(BM_MjpegFrameDecode);

// A live scene texture's per-frame work (engine/video_texture.hpp): take the newest 640x480 frame,
// convert it into the scene's texture bottom row first, compute its mean luminance and set the
// luminous object's brightness. Compare with BM_FrameToTexture/yuyv (the conversion alone).
class RepeatingFrameSource final : public VideoFrameSource {
 public:
  explicit RepeatingFrameSource(VideoFrame frame) : frame_(std::move(frame)) {}
  const VideoFrame* take_newest() override { return &frame_; }  // always "new": the worst case
  const std::string& name() const override { return name_; }

 private:
  VideoFrame frame_;
  std::string name_ = "bench";
};

void BM_LiveTextureUpdate(benchmark::State& state, VideoPixelFormat format) {
  const std::string text = R"({"camera": {"position": [0, 0, 3], "target": [0, 0, 0]},
    "objects": [{"name": "tv", "primitive": {"type": "grid", "size": [2, 1.5]}, "texture": "v4l2:/dev/video0"}],
    "scene_graph": {"luminous": [{"object": "tv"}], "head_lamp": {}}})";
  Result<scene::Scene> scene = scene::parse_scene(text, "bench.json");
  Result<scene::SceneGraphDesc> desc = scene::parse_scene_graph(text, "bench.json");
  if (!scene || !desc) return state.SkipWithError("the bench scene does not load");
  Result<std::unique_ptr<engine::FrameLoop>> loop = engine::FrameLoop::create(std::move(*scene), *desc);
  if (!loop) return state.SkipWithError(loop.error().message.c_str());
  RepeatingFrameSource source(camera_like_frame(format));
  engine::FrameLoop* const loops[] = {loop->get()};
  const uint32_t textures[] = {0};
  Result<std::unique_ptr<engine::VideoTexture>> video =
      engine::VideoTexture::create(source, loops, textures, kWidth, kHeight);
  if (!video) return state.SkipWithError(video.error().message.c_str());
  for (auto _ : state) {
    benchmark::DoNotOptimize((*video)->update());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_LiveTextureUpdate, yuyv, VideoPixelFormat::kYuyv);
BENCHMARK_CAPTURE(BM_LiveTextureUpdate, rgb24, VideoPixelFormat::kRgb24);

}  // namespace
}  // namespace gazelight::platform
