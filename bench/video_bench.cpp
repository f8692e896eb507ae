// Taking a 640x480 captured frame into an RGBA texture, ns per frame: YUYV (integer BT.601
// conversion), RGB24 repacking, MJPEG decoding (stb_image), and a plain memcpy of the YUYV
// bytes as the reference (the capture thread's one copy; a frame cannot cost less than this).
// Run pinned: taskset -c 1 build/release/bench/video_bench
#include <benchmark/benchmark.h>
#include <stb_image_write.h>

#include <cstring>
#include <random>
#include <vector>

#include "gazelight/platform/video_convert.hpp"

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

void BM_YuyvFrameToTexture(benchmark::State& state) {
  const VideoFrame frame = camera_like_frame(VideoPixelFormat::kYuyv);
  std::vector<raster::Rgba8> texture(static_cast<size_t>(kWidth) * kHeight);
  for (auto _ : state) {
    video_frame_to_rgba(frame, texture);
    benchmark::DoNotOptimize(texture.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_YuyvFrameToTexture);

void BM_Rgb24FrameToTexture(benchmark::State& state) {
  const VideoFrame frame = camera_like_frame(VideoPixelFormat::kRgb24);
  std::vector<raster::Rgba8> texture(static_cast<size_t>(kWidth) * kHeight);
  for (auto _ : state) {
    video_frame_to_rgba(frame, texture);
    benchmark::DoNotOptimize(texture.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Rgb24FrameToTexture);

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

}  // namespace
}  // namespace gazelight::platform
