// V4L2 tests that run inside the HIL guest (Debian's kernel under QEMU) against the vivid driver:
// capture (formats, streaming, a changing texture, YUYV conversion checked against vivid's own
// RGB), the v4l2out display backend, the output → capture loopback, faults (stream stopped,
// device closed mid-stream, the driver unbound and rebound under a running capture), and the real
// CLI's `gazelight bench --video` (put into the initramfs by hil.py --file) on vivid's webcam.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/v4l2-dv-timings.h>
#include <linux/videodev2.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/engine/video_texture.hpp"
#include "gazelight/platform/display.hpp"
#include "gazelight/platform/display_pacer.hpp"
#include "gazelight/platform/v4l2_capture.hpp"
#include "gazelight/platform/v4l2_device.hpp"
#include "gazelight/platform/video_convert.hpp"
#include "gazelight/scene/scene_loader.hpp"
#include "guest_process.hpp"

namespace gazelight::hil {
namespace {

using platform::CaptureRequest;
using platform::V4l2Capture;
using platform::VideoFrame;
using Clock = std::chrono::steady_clock;

/// The first /dev/videoN of the vivid driver with capability `cap`, or "".
std::string vivid_node(uint32_t cap) {
  for (int n = 0; n < 16; ++n) {
    const std::string path = "/dev/video" + std::to_string(n);
    Result<platform::V4l2DeviceInfo> info = platform::probe_v4l2(path);
    if (info && info->driver == "vivid" && (info->capabilities & cap) != 0) return path;
  }
  return "";
}

std::string capture_node() {
  return vivid_node(V4L2_CAP_VIDEO_CAPTURE);
}
std::string output_node() {
  return vivid_node(V4L2_CAP_VIDEO_OUTPUT);
}

/// Waits (polling, as the frame loop would) for a frame newer than `after`, up to `timeout`.
const VideoFrame* wait_for_frame(V4l2Capture& capture, uint64_t after, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    const VideoFrame* frame = capture.take_newest();
    if (frame != nullptr && frame->index > after) return frame;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return nullptr;
}

std::vector<raster::Rgba8> to_rgba(const VideoFrame& frame) {
  std::vector<raster::Rgba8> texels(static_cast<size_t>(frame.width) * static_cast<size_t>(frame.height));
  platform::video_frame_to_rgba(frame, texels);
  return texels;
}

CaptureRequest webcam_request(const std::string& device) {
  CaptureRequest request;
  request.device = device;
  request.width = 640;
  request.height = 480;
  request.frame_rate_hz = 25.0;
  request.input = 0;  // vivid's webcam input: a colour-bar test pattern with a frame counter
  return request;
}

int find_control(int fd, const std::string& name) {
  v4l2_queryctrl query{};
  query.id = V4L2_CTRL_FLAG_NEXT_CTRL;
  while (ioctl(fd, VIDIOC_QUERYCTRL, &query) == 0) {
    if (name == reinterpret_cast<const char*>(query.name)) return static_cast<int>(query.id);
    query.id |= V4L2_CTRL_FLAG_NEXT_CTRL;
  }
  return -1;
}

bool set_control(int fd, const std::string& name, int value) {
  const int id = find_control(fd, name);
  if (id < 0) return false;
  v4l2_control control{static_cast<uint32_t>(id), value};
  return ioctl(fd, VIDIOC_S_CTRL, &control) == 0;
}

// ------------------------------------------------------------------------------------ capture

TEST(VividCapture, FormatsEnumerated) {
  const std::string node = capture_node();
  ASSERT_FALSE(node.empty()) << "no vivid capture node under /dev/video*";
  Result<platform::V4l2DeviceInfo> info = platform::probe_v4l2(node);
  ASSERT_TRUE(info.ok()) << info.error().message;
  std::printf("%s", platform::describe(*info).c_str());
  EXPECT_TRUE(info->can_capture());
  EXPECT_TRUE(info->can_stream());
  EXPECT_GE(info->inputs.size(), 4u) << "vivid has webcam, TV, S-Video and HDMI inputs";
  bool yuyv_640 = false;
  bool rgb24 = false;
  for (const platform::V4l2FormatInfo& f : info->capture_formats) {
    rgb24 = rgb24 || f.fourcc == V4L2_PIX_FMT_RGB24;
    if (f.fourcc != V4L2_PIX_FMT_YUYV) continue;
    for (const platform::V4l2FrameSize& s : f.sizes) {
      if (s.width == 640 && s.height == 480) {
        yuyv_640 = true;
        EXPECT_FALSE(s.rates_hz.empty()) << "the webcam input lists frame intervals";
      }
    }
  }
  EXPECT_TRUE(yuyv_640) << platform::summarize_formats(info->capture_formats);
  EXPECT_TRUE(rgb24) << platform::summarize_formats(info->capture_formats);
}

TEST(VividCapture, FramesStreamAndTheTextureChanges) {
  Result<std::unique_ptr<V4l2Capture>> capture = V4l2Capture::open(webcam_request(capture_node()));
  ASSERT_TRUE(capture.ok()) << capture.error().message;
  const platform::CaptureStats stats = (*capture)->stats();
  EXPECT_EQ(stats.fourcc, V4L2_PIX_FMT_YUYV) << "YUYV is preferred";
  EXPECT_EQ(stats.width, 640);
  EXPECT_EQ(stats.height, 480);
  const VideoFrame* first = wait_for_frame(**capture, 0, std::chrono::seconds(10));
  ASSERT_NE(first, nullptr) << "no frame within 10 s";
  const std::vector<raster::Rgba8> first_texels = to_rgba(*first);
  const uint32_t first_sequence = first->sequence;
  const uint64_t first_index = first->index;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const VideoFrame* later = wait_for_frame(**capture, first_index, std::chrono::seconds(10));
  ASSERT_NE(later, nullptr) << "frames stopped after the first";
  EXPECT_GT(later->sequence, first_sequence);
  EXPECT_GT(later->timestamp_ns, 0u);
  // Frame age when the frame loop takes it: driver timestamp (CLOCK_MONOTONIC) to now.
  const double age_ms =
      static_cast<double>(static_cast<int64_t>(platform::monotonic_ns() - later->timestamp_ns)) / 1e6;
  std::printf(
      "capture: frame taken %.1f ms after the driver stamped it (vivid stamps its ideal frame time; TCG "
      "guest: not a hardware figure)\n",
      age_ms);
  const std::vector<raster::Rgba8> later_texels = to_rgba(*later);
  size_t changed = 0;
  for (size_t i = 0; i < first_texels.size(); ++i) changed += first_texels[i] == later_texels[i] ? 0 : 1;
  EXPECT_GT(changed, 0u) << "vivid's frame counter text changes every frame";
  const float luminance = platform::video_frame_mean_luminance(*later);
  EXPECT_GT(luminance, 0.1F);
  EXPECT_LT(luminance, 0.9F);
  std::printf("capture: %llu frames, %llu corrupt, %.1f Hz, %zu texels changed, mean luminance %.3f\n",
              static_cast<unsigned long long>((*capture)->stats().frames),
              static_cast<unsigned long long>((*capture)->stats().corrupt_frames), stats.frame_rate_hz,
              changed, static_cast<double>(luminance));
}

TEST(VividCapture, YuyvConversionMatchesVividsOwnRgb) {
  // The same colour-bar pattern captured as RGB24 (vivid's RGB) and as YUYV (converted by us).
  std::vector<std::vector<raster::Rgba8>> pictures;
  for (uint32_t fourcc : {V4L2_PIX_FMT_RGB24, V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_BGR24}) {
    CaptureRequest request = webcam_request(capture_node());
    request.formats = {fourcc};
    Result<std::unique_ptr<V4l2Capture>> capture = V4l2Capture::open(request);
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    const VideoFrame* frame = wait_for_frame(**capture, 0, std::chrono::seconds(10));
    ASSERT_NE(frame, nullptr) << platform::fourcc_name(fourcc) << ": no frame";
    pictures.push_back(to_rgba(*frame));
  }
  // Compare the middle of each of the eight bars on a row below the text (3/4 down).
  int worst = 0;
  for (int bar = 0; bar < 8; ++bar) {
    const size_t texel = static_cast<size_t>(360 * 640 + bar * 80 + 40);
    const raster::Rgba8 rgb = pictures[0][texel];
    for (size_t other = 1; other < pictures.size(); ++other) {
      const raster::Rgba8 c = pictures[other][texel];
      worst = std::max({worst, std::abs(c.r - rgb.r), std::abs(c.g - rgb.g), std::abs(c.b - rgb.b)});
    }
  }
  // vivid rounds its own RGB → YUV; BT.601 limited range loses about 1/219 per step both ways.
  EXPECT_LE(worst, 3) << "YUYV converted by gazelight differs from vivid's RGB24 by " << worst << " levels";
  EXPECT_EQ(pictures[0][360 * 640 + 40], pictures[2][360 * 640 + 40]) << "RGB24 and BGR24 agree exactly";
}

TEST(VividCapture, AFormatTheDeviceWillNotGiveIsAClearError) {
  CaptureRequest request = webcam_request(capture_node());
  request.formats = {V4L2_PIX_FMT_MJPEG};  // vivid has no compressed formats
  Result<std::unique_ptr<V4l2Capture>> capture = V4l2Capture::open(request);
  ASSERT_FALSE(capture.ok());
  const std::string& message = capture.error().message;
  EXPECT_NE(message.find(request.device + ": offers no format gazelight can use (wanted MJPG"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("YUYV"), std::string::npos) << "the error lists what the device offers: " << message;
}

// ------------------------------------------------------------------------------------ output

TEST(VividOutput, AcceptsFramesAtTheRequestedRate) {
  const std::string node = output_node();
  ASSERT_FALSE(node.empty()) << "no vivid output node under /dev/video*";
  platform::DisplayRequest request;
  request.width = 640;
  request.height = 480;
  request.refresh_hz = 30.0;
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_display("v4l2out:" + node, request);
  ASSERT_TRUE(display.ok()) << display.error().message;
  std::printf("%s\n", platform::describe((*display)->info()).c_str());
  EXPECT_EQ((*display)->info().backend, "v4l2out");
  constexpr int kFrames = 30;
  const uint64_t start = platform::monotonic_ns();
  for (int frame = 0; frame < kFrames; ++frame) {
    const raster::ColorView back = (*display)->back_buffer();
    for (int y = 0; y < back.height; ++y)
      std::memset(back.row(y), frame * 8, static_cast<size_t>(back.width) * 4);
    Result<platform::PresentResult> shown = (*display)->present();
    ASSERT_TRUE(shown.ok()) << "frame " << frame << ": " << shown.error().message;
    EXPECT_EQ(shown->refresh_index, static_cast<uint64_t>(frame));
  }
  const double seconds = static_cast<double>(platform::monotonic_ns() - start) / 1e9;
  std::printf("output: %d frames in %.3f s (%.1f Hz requested)\n", kFrames, seconds, request.refresh_hz);
  // Paced, not flooded: 30 frames at 30 Hz span at least 29 periods (a lower bound: a slow
  // machine only makes the span longer).
  EXPECT_GE(seconds, (kFrames - 1) / request.refresh_hz * 0.95);
}

// ------------------------------------------------------------------------------------ loopback

/// Routes vivid's HDMI output into its HDMI input (hil.md: input 3, output 1, 640x480p60 on both,
/// "Loop Video" on) and turns the capture's text overlay off.
void set_up_hdmi_loop(const std::string& capture, const std::string& output) {
  const int cap = open(capture.c_str(), O_RDWR);
  const int out = open(output.c_str(), O_RDWR);
  ASSERT_GE(cap, 0) << capture;
  ASSERT_GE(out, 0) << output;
  int input = 3;
  int output_index = 1;
  EXPECT_EQ(ioctl(cap, VIDIOC_S_INPUT, &input), 0) << "S_INPUT 3 (HDMI): " << std::strerror(errno);
  EXPECT_EQ(ioctl(out, VIDIOC_S_OUTPUT, &output_index), 0) << "S_OUTPUT 1 (HDMI): " << std::strerror(errno);
  v4l2_dv_timings timings = V4L2_DV_BT_CEA_640X480P59_94;
  EXPECT_EQ(ioctl(cap, VIDIOC_S_DV_TIMINGS, &timings), 0) << "capture S_DV_TIMINGS: " << std::strerror(errno);
  timings = V4L2_DV_BT_CEA_640X480P59_94;
  EXPECT_EQ(ioctl(out, VIDIOC_S_DV_TIMINGS, &timings), 0) << "output S_DV_TIMINGS: " << std::strerror(errno);
  EXPECT_TRUE(set_control(cap, "Loop Video", 1)) << "vivid's Loop Video control";
  set_control(cap, "OSD Text Mode", 2);  // no text over the looped picture, where the control exists
  close(out);
  close(cap);
}

/// A picture that differs per pattern number in every channel and position.
void draw_pattern(const raster::ColorView& view, int pattern) {
  for (int y = 0; y < view.height; ++y) {
    uint8_t* row = view.row(y);
    for (int x = 0; x < view.width; ++x) {
      row[4 * x] = static_cast<uint8_t>(x + 37 * pattern);
      row[4 * x + 1] = static_cast<uint8_t>(y + 11 * pattern);
      row[4 * x + 2] = static_cast<uint8_t>((x ^ y) + 101 * pattern);
      row[4 * x + 3] = 255;
    }
  }
}

/// Bytes of `frame` (RGB24) that differ from the RGBA `view`.
size_t differing_bytes(const VideoFrame& frame, const raster::ColorView& view) {
  size_t differing = 0;
  for (int y = 0; y < frame.height && y < view.height; ++y) {
    const uint8_t* got = frame.row(y).data();
    const uint8_t* want = view.row(y);
    for (int x = 0; x < frame.width; ++x) {
      for (int c = 0; c < 3; ++c) differing += got[3 * x + c] != want[4 * x + c] ? 1 : 0;
    }
  }
  return differing;
}

TEST(VividLoopback, CaptureReturnsExactlyWhatWasWritten) {
  const std::string cap_node = capture_node();
  const std::string out_node = output_node();
  ASSERT_FALSE(cap_node.empty() || out_node.empty());
  set_up_hdmi_loop(cap_node, out_node);
  // vivid loops only when both queues use the same format and size: RGB24 on both.
  platform::DisplayRequest request;
  request.width = 640;
  request.height = 480;
  request.refresh_hz = 120.0;  // faster than vivid's 60 Hz: DQBUF back-pressure keeps its queue full
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_display("v4l2out:" + out_node + ",format=RGB3", request);
  ASSERT_TRUE(display.ok()) << display.error().message;
  CaptureRequest capture_request;
  capture_request.device = cap_node;
  capture_request.formats = {V4L2_PIX_FMT_RGB24};
  capture_request.frame_rate_hz = 0.0;  // HDMI: the timings set the rate
  Result<std::unique_ptr<V4l2Capture>> capture = V4l2Capture::open(capture_request);
  ASSERT_TRUE(capture.ok()) << capture.error().message;
  ASSERT_EQ((*capture)->stats().width, 640);
  for (int pattern = 1; pattern <= 3; ++pattern) {
    const raster::ColorView back = (*display)->back_buffer();
    draw_pattern(back, pattern);
    size_t best = SIZE_MAX;
    int frames_seen = 0;
    const auto deadline = Clock::now() + std::chrono::seconds(15);
    while (best != 0 && Clock::now() < deadline) {
      Result<platform::PresentResult> shown = (*display)->present();
      ASSERT_TRUE(shown.ok()) << shown.error().message;
      if (const VideoFrame* frame = (*capture)->take_newest(); frame != nullptr) {
        ++frames_seen;
        best = std::min(best, differing_bytes(*frame, back));
      }
    }
    EXPECT_EQ(best, 0u) << "pattern " << pattern << ": no captured frame equals the written one ("
                        << frames_seen << " frames seen, the closest differs in " << best << " bytes)";
    std::printf("loopback: pattern %d came back exactly after %d captured frames\n", pattern, frames_seen);
  }
}

// ------------------------------------------------------------------------------------ faults

TEST(VividFaults, StreamStoppedMidStreamKeepsTheHeldFrame) {
  Result<std::unique_ptr<V4l2Capture>> capture = V4l2Capture::open(webcam_request(capture_node()));
  ASSERT_TRUE(capture.ok()) << capture.error().message;
  const VideoFrame* frame = wait_for_frame(**capture, 0, std::chrono::seconds(10));
  ASSERT_NE(frame, nullptr);
  const std::vector<uint8_t> bytes = frame->bytes;
  const uint64_t index = frame->index;
  (*capture)->stop();  // STREAMOFF while the driver is filling buffers
  (*capture)->stop();  // twice is harmless
  EXPECT_FALSE((*capture)->stats().streaming);
  EXPECT_EQ((*capture)->held().index, index);
  EXPECT_EQ((*capture)->held().bytes, bytes) << "the held frame is the last good one";
  (void)(*capture)->take_newest();  // at most one frame published before the stop
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ((*capture)->take_newest(), nullptr) << "no frame after STREAMOFF";
  // The device is free again: a new capture streams.
  Result<std::unique_ptr<V4l2Capture>> again = V4l2Capture::open(webcam_request(capture_node()));
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_NE(wait_for_frame(**again, 0, std::chrono::seconds(10)), nullptr);
}

TEST(VividFaults, DeviceClosedMidStreamRepeatedly) {
  for (int round = 0; round < 5; ++round) {
    Result<std::unique_ptr<V4l2Capture>> capture = V4l2Capture::open(webcam_request(capture_node()));
    ASSERT_TRUE(capture.ok()) << "round " << round << ": " << capture.error().message;
    std::this_thread::sleep_for(std::chrono::milliseconds(30 * round));  // close at different points
  }
  platform::DisplayRequest request;
  request.width = 640;
  request.height = 480;
  request.refresh_hz = 60.0;
  for (int round = 0; round < 3; ++round) {
    Result<std::unique_ptr<platform::DisplayBackend>> display =
        platform::open_display("v4l2out:" + output_node(), request);
    ASSERT_TRUE(display.ok()) << display.error().message;
    for (int frame = 0; frame < round * 3; ++frame) ASSERT_TRUE((*display)->present().ok());
  }
  Result<std::unique_ptr<V4l2Capture>> capture = V4l2Capture::open(webcam_request(capture_node()));
  ASSERT_TRUE(capture.ok()) << capture.error().message;
  EXPECT_NE(wait_for_frame(**capture, 0, std::chrono::seconds(10)), nullptr);
}

bool write_sysfs(const std::string& path, const std::string& value) {
  std::ofstream file(path);
  file << value;
  file.flush();
  return static_cast<bool>(file);
}

TEST(VividUnplug, DriverUnboundUnderACaptureIsReportedOnceAndRecovered) {
  const std::string node = capture_node();
  std::mutex mutex;
  std::vector<std::string> reports;
  CaptureRequest request = webcam_request(node);
  request.retry_min_ms = 50;
  request.retry_max_ms = 400;
  request.report = [&](const std::string& message) {
    std::lock_guard lock(mutex);
    reports.push_back(message);
    std::printf("report: %s\n", message.c_str());
  };
  Result<std::unique_ptr<V4l2Capture>> capture = V4l2Capture::open(request);
  ASSERT_TRUE(capture.ok()) << capture.error().message;
  const VideoFrame* frame = wait_for_frame(**capture, 0, std::chrono::seconds(10));
  ASSERT_NE(frame, nullptr);
  const uint64_t held = frame->index;
  const std::string driver = "/sys/bus/platform/drivers/vivid/";
  ASSERT_TRUE(write_sysfs(driver + "unbind", "vivid.0")) << "cannot unbind vivid.0: " << std::strerror(errno);
  auto deadline = Clock::now() + std::chrono::seconds(10);
  while ((*capture)->stats().faults < 3 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_GE((*capture)->stats().faults, 3u) << "the lost device and failed reopens are counted";
  // A frame published just before the unbind may still be waiting: take it, then nothing more
  // arrives while the device is gone and the held frame stays.
  (void)(*capture)->take_newest();
  const uint64_t last_good = (*capture)->held().index;
  EXPECT_GE(last_good, held);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ((*capture)->take_newest(), nullptr) << "no frames while the device is gone";
  EXPECT_EQ((*capture)->held().index, last_good) << "the texture keeps its last good frame";
  EXPECT_FALSE((*capture)->held().bytes.empty());
  {
    std::lock_guard lock(mutex);
    ASSERT_EQ(reports.size(), 1u) << "one report per loss, not one per retry";
    EXPECT_NE(reports[0].find(node), std::string::npos) << reports[0];
  }
  ASSERT_TRUE(write_sysfs(driver + "bind", "vivid.0")) << "cannot rebind vivid.0: " << std::strerror(errno);
  deadline = Clock::now() + std::chrono::seconds(15);
  while ((*capture)->stats().recoveries == 0 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ((*capture)->stats().recoveries, 1u) << "capture did not come back after the rebind";
  EXPECT_NE(wait_for_frame(**capture, last_good, std::chrono::seconds(10)), nullptr)
      << "no frames after recovery";
  std::lock_guard lock(mutex);
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_NE(reports[1].find("streaming again"), std::string::npos) << reports[1];
}

// ------------------------------------------------------------------------------------ scene texture

/// A TV (a luminous grid seen straight on, c1 5: the head lamp is 5 × its brightness) showing vivid.
Result<std::unique_ptr<engine::FrameLoop>> tv_scene(const std::string& device) {
  const std::string text = R"({"camera": {"position": [0, 0, 3], "target": [0, 0, 0]},
    "lights": [{"position": [0, 0, 1, 0]}],
    "objects": [{"name": "tv", "primitive": {"type": "grid", "size": [2, 1.5]},
                 "transform": {"rotate_deg": [90, 0, 0]}, "texture": "v4l2:)" +
                           device + R"("}],
    "scene_graph": {"luminous": [{"object": "tv", "c1": 5}], "head_lamp": {}}})";
  Result<scene::Scene> scene = scene::parse_scene(text, "tv.json");
  if (!scene) return scene.error();
  Result<scene::SceneGraphDesc> desc = scene::parse_scene_graph(text, "tv.json");
  if (!desc) return desc.error();
  return engine::FrameLoop::create(std::move(*scene), *desc);
}

/// The index of the entry called `name` in the menu control `control` (vivid's "Test Pattern",
/// "Timestamp Source"), or −1.
int menu_index(int fd, const std::string& control, const std::string& name) {
  const int id = find_control(fd, control);
  if (id < 0) return -1;
  v4l2_queryctrl query{};
  query.id = static_cast<uint32_t>(id);
  if (ioctl(fd, VIDIOC_QUERYCTRL, &query) != 0) return -1;
  for (int index = query.minimum; index <= query.maximum; ++index) {
    v4l2_querymenu item{};
    item.id = query.id;
    item.index = static_cast<uint32_t>(index);
    if (ioctl(fd, VIDIOC_QUERYMENU, &item) == 0 && name == reinterpret_cast<const char*>(item.name))
      return index;
  }
  return -1;
}

int test_pattern_index(int fd, const std::string& name) {
  return menu_index(fd, "Test Pattern", name);
}

/// Mean texel luma (0..255) of the texture, as rendered content: the video really is in it.
double texture_luma(const raster::Texture& texture) {
  double sum = 0.0;
  for (int y = 0; y < texture.height(); y += 8) {
    for (int x = 0; x < texture.width(); x += 8) {
      const raster::Rgba8 c = texture.texel(x, y);
      sum += 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
    }
  }
  return sum / ((texture.height() / 8) * (texture.width() / 8));
}

TEST(VividSceneTexture, TheTvShowsTheFeedAndTheHeadLampFollowsItsBrightness) {
  const std::string node = capture_node();
  ASSERT_FALSE(node.empty()) << "no vivid capture node under /dev/video*";
  Result<std::unique_ptr<engine::FrameLoop>> loop = tv_scene(node);
  ASSERT_TRUE(loop.ok()) << loop.error().message;
  Result<std::unique_ptr<V4l2Capture>> capture = V4l2Capture::open(webcam_request(node));
  ASSERT_TRUE(capture.ok()) << capture.error().message;
  const platform::CaptureStats stats = (*capture)->stats();
  engine::FrameLoop* const loops[] = {loop->get()};
  const uint32_t textures[] = {(*loop)->scene().video_textures.at(0).texture};
  Result<std::unique_ptr<engine::VideoTexture>> video =
      engine::VideoTexture::create(**capture, loops, textures, stats.width, stats.height);
  ASSERT_TRUE(video.ok()) << video.error().message;
  const int control_fd = open(node.c_str(), O_RDWR);
  ASSERT_GE(control_fd, 0) << node;
  const hmd::Camera camera = (*loop)->scene().camera.camera(4.0f / 3.0f);
  raster::ColorBuffer color(64, 48, raster::PixelFormat::kRgba8888);
  raster::DepthBuffer depth(64, 48);
  std::vector<double> latency_ms;
  std::vector<double> update_ms;

  // Shows frames for up to `timeout`, until `enough` frames of the current pattern were rendered;
  // returns the brightness of the last. Every frame: the head lamp is c1 × brightness.
  auto show = [&](int enough, std::chrono::milliseconds timeout, bool skip_first) {
    int shown = 0;
    const auto deadline = Clock::now() + timeout;
    size_t changes = 0;
    std::vector<raster::Rgba8> previous;
    while (shown < enough && Clock::now() < deadline) {
      const uint64_t start = platform::monotonic_ns();
      if (!(*video)->update()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(4));
        continue;
      }
      const uint64_t converted = platform::monotonic_ns();
      (*loop)->update(0.0);
      (*loop)->render_eye(camera, {color.view(), depth.view()}, {0, 0, 64, 48});
      // The frame as good as presented: from the driver's capture stamp to a rendered eye.
      // Signed: vivid stamps its ideal frame time, which can be ahead of CLOCK_MONOTONIC under TCG.
      latency_ms.push_back(static_cast<double>(static_cast<int64_t>(platform::monotonic_ns() -
                                                                    (*video)->shown_timestamp_ns())) /
                           1e6);
      update_ms.push_back(static_cast<double>(converted - start) / 1e6);
      EXPECT_NEAR((*loop)->head_lamp_intensity(), 5.0f * (*video)->brightness(), 1e-3f);
      const std::span<raster::Rgba8> texels = (*loop)->texture_for_update(textures[0]).texels_for_update();
      if (!previous.empty() && !std::equal(texels.begin(), texels.end(), previous.begin())) ++changes;
      previous.assign(texels.begin(), texels.end());
      // The first frame after a pattern switch may still be the old pattern.
      if (skip_first && shown == 0) previous.clear();
      ++shown;
    }
    EXPECT_EQ(shown, enough) << "only " << shown << " frames within " << timeout.count() << " ms";
    return std::pair<float, size_t>((*video)->brightness(), changes);
  };

  // Colour bars with vivid's frame counter: the texture changes frame to frame.
  const auto [bars, bar_changes] = show(5, std::chrono::seconds(10), false);
  EXPECT_GE(bar_changes, 3u) << "the TV texture changes from frame to frame";
  EXPECT_GT(bars, 0.2f);
  EXPECT_LT(bars, 0.8f);
  const double bars_luma = texture_luma((*loop)->texture_for_update(textures[0]));

  const int black = test_pattern_index(control_fd, "100% Black");
  const int white = test_pattern_index(control_fd, "100% White");
  ASSERT_GE(black, 0) << "vivid's Test Pattern menu has no \"100% Black\"";
  ASSERT_GE(white, 0) << "vivid's Test Pattern menu has no \"100% White\"";
  ASSERT_TRUE(set_control(control_fd, "Test Pattern", black));
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // frames already queued are old
  const float dark = show(3, std::chrono::seconds(5), true).first;
  ASSERT_TRUE(set_control(control_fd, "Test Pattern", white));
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  const float bright = show(3, std::chrono::seconds(5), true).first;
  const double white_luma = texture_luma((*loop)->texture_for_update(textures[0]));
  set_control(control_fd, "Test Pattern", 0);
  close(control_fd);

  // Black and white, each with vivid's counter text (about a tenth of the picture, measured 0.096 and
  // 0.900): the brightness follows the picture.
  EXPECT_LT(dark, 0.15f);
  EXPECT_GT(bright, 0.85f);
  EXPECT_LT(dark, bars);
  EXPECT_GT(bright, bars);
  EXPECT_GT(white_luma, bars_luma) << "the texture holds the white frame";
  std::sort(latency_ms.begin(), latency_ms.end());
  std::sort(update_ms.begin(), update_ms.end());
  std::printf(
      "scene texture: brightness bars %.3f, black %.3f, white %.3f; head lamp %.3f at white; %zu frames; "
      "capture stamp -> eye rendered p50 %.1f ms max %.1f ms; update (take + convert 640x480 + luminance) "
      "p50 "
      "%.2f ms (TCG guest: not a hardware figure)\n",
      static_cast<double>(bars), static_cast<double>(dark), static_cast<double>(bright),
      static_cast<double>((*loop)->head_lamp_intensity()), latency_ms.size(),
      latency_ms[latency_ms.size() / 2], latency_ms.back(), update_ms[update_ms.size() / 2]);
}

// ------------------------------------------------------------------------------------ bench

constexpr const char* kCli = "/hil/bin/gazelight";

/// Runs `gazelight ARGS...` to its end with stdout and stderr in `log`; the wait status, or −1 when
/// it did not end within `limit` (then it is killed).
int run_cli(const std::vector<std::string>& args, const std::string& log, std::chrono::seconds limit) {
  std::vector<std::string> argv{kCli};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess cli(std::move(argv), log);
  return cli.wait_exit(limit);
}

// `gazelight video probe` against what the driver itself answers: its driver name, card and every
// capture format's fourcc (read here with VIDIOC_QUERYCAP / VIDIOC_ENUM_FMT), and a clear error for
// a node that does not exist.
TEST(VividProbe, GazelightVideoProbeListsWhatTheDriverOffers) {
  const std::string node = capture_node();
  ASSERT_FALSE(node.empty()) << "no vivid capture node under /dev/video*";
  ASSERT_TRUE(std::filesystem::exists(kCli)) << kCli << " is not in the initramfs (hil.py --file)";
  const int fd = open(node.c_str(), O_RDWR);
  ASSERT_GE(fd, 0) << node;
  v4l2_capability caps{};
  ASSERT_EQ(ioctl(fd, VIDIOC_QUERYCAP, &caps), 0);
  std::vector<std::string> fourccs;
  for (uint32_t index = 0;; ++index) {
    v4l2_fmtdesc format{};
    format.index = index;
    format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (ioctl(fd, VIDIOC_ENUM_FMT, &format) != 0) break;
    // Printed as its four characters, a byte outside ASCII (the big-endian flag, bit 31) as '.'.
    std::string name;
    for (int i = 0; i < 4; ++i) {
      const auto c = static_cast<char>((format.pixelformat >> (8 * i)) & 0xFF);
      name += c >= 0x20 && c < 0x7F ? c : '.';
    }
    fourccs.push_back(name);
  }
  close(fd);
  ASSERT_FALSE(fourccs.empty());
  const std::string log = "/tmp/video-probe.log";
  const int status = run_cli({"video", "probe", node}, log, std::chrono::seconds(60));
  const std::string output = read_text_file(log);
  std::cout << output;
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "wait status " << status << ":\n" << output;
  EXPECT_NE(output.find("device: " + node), std::string::npos);
  EXPECT_NE(output.find(std::string("driver: ") + reinterpret_cast<const char*>(caps.driver)),
            std::string::npos);
  EXPECT_NE(output.find(std::string("card: ") + reinterpret_cast<const char*>(caps.card)), std::string::npos);
  EXPECT_NE(output.find("capture formats:"), std::string::npos);
  for (const std::string& fourcc : fourccs) {
    std::string trimmed = fourcc;
    while (!trimmed.empty() && trimmed.back() == ' ') trimmed.pop_back();
    EXPECT_NE(output.find(trimmed), std::string::npos) << "format " << fourcc << " missing";
  }
  const int missing =
      run_cli({"video", "probe", "/dev/video99"}, "/tmp/video-probe-missing.log", std::chrono::seconds(30));
  const std::string error = read_text_file("/tmp/video-probe-missing.log");
  EXPECT_TRUE(WIFEXITED(missing) && WEXITSTATUS(missing) == 2) << "wait status " << missing;
  EXPECT_NE(error.find("/dev/video99"), std::string::npos) << error;
}

TEST(VividBench, GazelightBenchMeasuresTheLiveVideoTexture) {
  const std::string node = capture_node();
  ASSERT_FALSE(node.empty()) << "no vivid capture node under /dev/video*";
  ASSERT_TRUE(std::filesystem::exists(kCli)) << kCli << " is not in the initramfs (hil.py --file)";
  // The webcam input (the loopback suite selected HDMI), stamped at the start of exposure: vivid's
  // default, end of frame, adds 90 % of a period to its ideal frame time, ahead of the delivery.
  const int control_fd = open(node.c_str(), O_RDWR);
  ASSERT_GE(control_fd, 0) << node;
  int input = 0;
  EXPECT_EQ(ioctl(control_fd, VIDIOC_S_INPUT, &input), 0) << "S_INPUT 0 (webcam): " << std::strerror(errno);
  const int start_of_exposure = menu_index(control_fd, "Timestamp Source", "Start of Exposure");
  EXPECT_GE(start_of_exposure, 0) << "vivid's Timestamp Source menu has no \"Start of Exposure\"";
  EXPECT_TRUE(set_control(control_fd, "Timestamp Source", start_of_exposure));
  close(control_fd);

  // A luminous TV (the device feeds its "v4l2:" texture) on a 160x120-per-eye HMD: the TCG guest
  // rasterises slowly, and the 640x480 frame's conversion is the same at any eye size. Small eyes
  // let frames keep the 60 Hz pace, so some repeat the 25 Hz camera's frame, as on a headset.
  const std::string scene = "/tmp/bench-tv.json";
  std::ofstream(scene) << R"({"camera": {"position": [0, 0, 3], "target": [0, 0, 0]},
    "lights": [{"position": [0, 0, 1, 0]}],
    "objects": [{"name": "tv", "primitive": {"type": "grid", "size": [2, 1.5]},
                 "transform": {"rotate_deg": [90, 0, 0]}, "texture": "v4l2:/dev/video0"}],
    "scene_graph": {"luminous": [{"object": "tv", "c1": 5}], "head_lamp": {}}})";
  const std::string hmd = "/tmp/bench-hmd.json";
  std::ofstream(hmd) << R"({"name": "small", "eye_width": 160, "eye_height": 120, "fov_diagonal_deg": 40,
                            "stereo": "side-by-side"})";
  const std::string json_path = "/tmp/bench-video.json";
  const std::string log = "/tmp/bench-video.log";
  const uint64_t start = platform::monotonic_ns();
  const int status = run_cli({"bench", "--scene", scene, "--hmd", hmd, "--video", node, "--no-mesa",
                              "--frames", "30", "--warmup", "5", "--json", json_path},
                             log, std::chrono::seconds(120));
  const double seconds = static_cast<double>(platform::monotonic_ns() - start) / 1e9;
  // vivid's default stamps again for whatever runs next.
  if (const int fd = open(node.c_str(), O_RDWR); fd >= 0) {
    set_control(fd, "Timestamp Source", menu_index(fd, "Timestamp Source", "End of Frame"));
    close(fd);
  }
  const std::string output = read_text_file(log);
  std::cout << output;
  std::printf("gazelight bench --video took %.1f s in the guest\n", seconds);
  ASSERT_NE(status, -1) << "gazelight bench did not end within 120 s:\n" << output;
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "wait status " << status;
  EXPECT_NE(output.find("frames paced at the HMD's 60 Hz"), std::string::npos);

  const nlohmann::json report = nlohmann::json::parse(read_text_file(json_path), nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << json_path << " is not JSON";
  ASSERT_TRUE(report.contains("video") && report["video"].size() == 1) << report.dump(2);
  const nlohmann::json& video = report["video"][0];
  ASSERT_FALSE(video.contains("failure")) << video["failure"];
  EXPECT_EQ(video["device"], node);
  EXPECT_EQ(video["format"], "YUYV");
  EXPECT_EQ(video["width"], 640);
  EXPECT_EQ(video["height"], 480);
  EXPECT_EQ(video["new_frames"].get<int>() + video["repeated_frames"].get<int>(), 30);
  EXPECT_GT(video["new_frames"].get<int>(), 0) << "frames were new";
  const nlohmann::json& update = video["stages"]["video texture (take + convert)"];
  EXPECT_EQ(update["frames"], 30);
  EXPECT_GT(video["video_texture_new_frames"]["p50_ms"].get<double>(), 0.0) << "a new frame is converted";
  EXPECT_EQ(video["video_texture_new_frames"]["frames"], video["new_frames"]);
  for (const char* age : {"frame_age_every_frame", "frame_age_new_frames"}) {
    EXPECT_GT(video[age]["p50_ms"].get<double>(), 0.0) << age << ": the capture stamp precedes the present";
    EXPECT_LE(video[age]["p50_ms"].get<double>(), video[age]["max_ms"].get<double>()) << age;
  }
  EXPECT_TRUE(report["allocations_counted"].get<bool>()) << "the release CLI counts allocations";
  EXPECT_EQ(video["allocations"], 0) << "the video frames allocate nothing";
  EXPECT_EQ(video["faults"], 0);
}

}  // namespace
}  // namespace gazelight::hil
