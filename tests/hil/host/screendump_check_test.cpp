// Host side of the HIL display tests: every QEMU screendump the guest took must show exactly the
// frame it rendered (at the top left of the scan-out, black elsewhere), and the frame-sequential
// dumps must alternate left, right, ... with the matching sync code. The dumps of `gazelight run`
// inside the guest must equal the PNG frames this machine's gazelight writes for the same scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>

#include "gazelight/hmd/sync_code.hpp"
#include "gazelight/platform/image_io.hpp"
#include "hil_patterns.hpp"
#include "image_compare.hpp"

namespace gazelight::hil {
namespace {

const std::string kOut = GAZELIGHT_HIL_OUT;

struct Dump {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;
};

/// Reads QEMU's screendump format: binary PPM (P6, maxval 255).
std::optional<Dump> read_ppm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int maxval = 0;
  Dump dump;
  in >> magic >> dump.width >> dump.height >> maxval;
  if (!in || magic != "P6" || maxval != 255 || dump.width <= 0 || dump.height <= 0) return std::nullopt;
  in.get();
  std::vector<uint8_t> rgb(static_cast<size_t>(dump.width) * dump.height * 3);
  in.read(reinterpret_cast<char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
  if (!in) return std::nullopt;
  dump.rgba.resize(static_cast<size_t>(dump.width) * dump.height * 4);
  for (size_t i = 0, j = 0; i < rgb.size(); i += 3, j += 4) {
    dump.rgba[j] = rgb[i];
    dump.rgba[j + 1] = rgb[i + 1];
    dump.rgba[j + 2] = rgb[i + 2];
    dump.rgba[j + 3] = 255;
  }
  return dump;
}

/// The expected frame placed at the top left of a black scan-out of the dump's size.
std::vector<uint8_t> expected_scanout(const raster::ColorBuffer& frame, int width, int height) {
  std::vector<uint8_t> rgba(static_cast<size_t>(width) * height * 4, 0);
  for (size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
  const std::vector<uint8_t> image = test::to_rgba(frame);
  for (int y = 0; y < std::min(height, frame.height()); ++y) {
    for (int x = 0; x < std::min(width, frame.width()); ++x) {
      for (int c = 0; c < 4; ++c) {
        rgba[(static_cast<size_t>(y) * width + x) * 4 + c] =
            image[(static_cast<size_t>(y) * frame.width() + x) * 4 + c];
      }
    }
  }
  return rgba;
}

/// Compares a dump with the scan-out it must show (`expected_of` builds it for the dump's size);
/// returns "" or what differs (a diff PNG is written).
std::string check_dump_against(const std::string& name, int expected_width, int expected_height,
                               const std::function<std::vector<uint8_t>(int, int)>& expected_of) {
  const std::string path = kOut + "/" + name + ".ppm";
  if (!std::filesystem::exists(path)) return "missing screendump " + path + " (did the guest test run?)";
  const std::optional<Dump> dump = read_ppm(path);
  if (!dump) return path + " is not a binary PPM";
  if (expected_width > 0 && (dump->width != expected_width || dump->height != expected_height)) {
    return name + ": scan-out is " + std::to_string(dump->width) + "x" + std::to_string(dump->height) +
           ", expected " + std::to_string(expected_width) + "x" + std::to_string(expected_height);
  }
  const std::vector<uint8_t> expected = expected_of(dump->width, dump->height);
  const test::ImageDifference diff = test::compare_rgba(dump->rgba, expected, dump->width, dump->height);
  if (diff.differing_pixels == 0) return "";
  const std::string diff_png =
      test::write_diff_png("hil-" + name, dump->rgba, expected, dump->width, dump->height);
  return name + ": " + std::to_string(diff.differing_pixels) + " pixels differ (first at " +
         std::to_string(diff.first_differing_x) + "," + std::to_string(diff.first_differing_y) +
         ", max channel difference " + std::to_string(diff.max_channel_difference) + "); diff " + diff_png;
}

/// Compares a dump with the test pattern its name stands for (hil_patterns.hpp).
std::string check_dump(const std::string& name, int expected_width, int expected_height) {
  const std::optional<raster::ColorBuffer> frame = expected_dump(name);
  if (!frame) return name + ": no expected image for this name";
  return check_dump_against(name, expected_width, expected_height,
                            [&](int width, int height) { return expected_scanout(*frame, width, height); });
}

TEST(HilScreendumps, KmsModesShowTheRenderedFrame) {
  for (const ModeCase& mode : kms_mode_cases()) {
    const std::string problem = check_dump(kms_mode_dump(mode.width, mode.height), mode.width, mode.height);
    EXPECT_EQ(problem, "");
  }
}

TEST(HilScreendumps, SideBySideV8OnKmsAndFbdev) {
  EXPECT_EQ(check_dump("kms-sbs-v8", 1280, 480), "");
  EXPECT_EQ(check_dump("fbdev-sbs-v8", 1600, 600), "");  // the boot mode; the frame at its top left
}

void check_frame_sequential(const std::string& backend, int width, int height) {
  for (int frame = 0; frame < kFrameSequentialDumps; ++frame) {
    const hmd::Eye expected_eye = frame % 2 == 0 ? hmd::Eye::kLeft : hmd::Eye::kRight;
    const hmd::Eye other = expected_eye == hmd::Eye::kLeft ? hmd::Eye::kRight : hmd::Eye::kLeft;
    const std::string name = frame_sequential_dump(backend, frame, expected_eye);
    EXPECT_FALSE(std::filesystem::exists(kOut + "/" + frame_sequential_dump(backend, frame, other) + ".ppm"))
        << backend << " frame " << frame << " showed the wrong eye";
    EXPECT_EQ(check_dump(name, width, height), "");
    // The sync code, read from the dump itself, names the eye.
    const std::optional<Dump> dump = read_ppm(kOut + "/" + name + ".ppm");
    if (!dump) continue;
    raster::ColorView view;
    view.pixels = const_cast<uint8_t*>(dump->rgba.data());
    view.width = 800;
    view.height = 600;
    view.stride_bytes = dump->width * 4;
    view.format = raster::PixelFormat::kRgba8888;
    EXPECT_EQ(hmd::read_sync_code(view), expected_eye) << name;
  }
}

TEST(HilScreendumps, FrameSequentialAlternatesWithSyncCodeOnKms) {
  check_frame_sequential("kms", 800, 600);
}
TEST(HilScreendumps, FrameSequentialAlternatesWithSyncCodeOnFbdev) {
  check_frame_sequential("fbdev", 1600, 600);
}

TEST(HilScreendumps, TwoHeadsShowOneEyeEach) {
  for (const char* name :
       {"kms-2head-0-left", "kms-2head-0-right", "kms-2head-1-left", "kms-2head-1-right"}) {
    EXPECT_EQ(check_dump(name, 640, 480), "");
  }
}

// ------------------------------------------------- `gazelight run` inside the guest (run_guest_test)

/// The frames `gazelight run --display png:` writes on this machine for the guest's scene.
std::vector<platform::RgbaImage> host_frames(const std::string& name, const std::string& args, int frames) {
  const std::string dir = kOut + "/host-" + name;
  std::filesystem::remove_all(dir);
  const std::string command = std::string("'") + GAZELIGHT_CLI + "' run '" + GAZELIGHT_HIL_RUN_SCENE + "' " +
                              args + " --frames " + std::to_string(frames) + " --display png:" + dir +
                              " --out " + dir + " > " + dir + ".log 2>&1";
  std::vector<platform::RgbaImage> images;
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command << " failed; see " << dir << ".log";
  for (int frame = 0; frame < frames; ++frame) {
    char file[32];
    std::snprintf(file, sizeof file, "/frame-%06d.png", frame);
    Result<platform::RgbaImage> image = platform::load_image(dir + file);
    EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error().message);
    if (image.ok()) images.push_back(std::move(*image));
  }
  return images;
}

/// Columns [x, x + width) of `image` at the top left of a black scan-out.
std::function<std::vector<uint8_t>(int, int)> placed(const platform::RgbaImage& image, int x, int width) {
  return [&image, x, width](int dump_width, int dump_height) {
    std::vector<uint8_t> rgba(static_cast<size_t>(dump_width) * dump_height * 4, 0);
    for (size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
    for (int row = 0; row < std::min(dump_height, image.height); ++row) {
      for (int column = 0; column < std::min({dump_width, width, image.width - x}); ++column) {
        const size_t from = (static_cast<size_t>(row) * image.width + x + column) * 4;
        std::copy_n(
            image.rgba.begin() + static_cast<std::ptrdiff_t>(from), 4,
            rgba.begin() + static_cast<std::ptrdiff_t>((static_cast<size_t>(row) * dump_width + column) * 4));
      }
    }
    return rgba;
  };
}

TEST(HilRunScreendumps, SideBySideV8OnKmsFbdevAndTwoCardsEqualsThePngFrame) {
  const std::vector<platform::RgbaImage> frames = host_frames("v8", "--hmd v8", 1);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].width, 1280);
  EXPECT_EQ(check_dump_against("run-kms-sbs-v8", 1280, 480, placed(frames[0], 0, 1280)), "");
  EXPECT_EQ(check_dump_against("run-fbdev-sbs-v8", 1600, 600, placed(frames[0], 0, 1280)), "");
  EXPECT_EQ(check_dump_against("run-kms2-v8-left", 640, 480, placed(frames[0], 0, 640)), "");
  EXPECT_EQ(check_dump_against("run-kms2-v8-right", 640, 480, placed(frames[0], 640, 640)), "");
}

TEST(HilRunScreendumps, FrameSequential5dtOnKmsEqualsThePngFrameOfTheSameEye) {
  // PNG frame 0 is the left eye, frame 1 the right one; the dump's sync code says which it shows.
  const std::vector<platform::RgbaImage> frames = host_frames("5dt", "--hmd 5dt-800 --sync-code", 2);
  ASSERT_EQ(frames.size(), 2u);
  const std::optional<Dump> dump = read_ppm(kOut + "/run-kms-fs-5dt.ppm");
  ASSERT_TRUE(dump.has_value()) << "missing or bad " << kOut << "/run-kms-fs-5dt.ppm";
  raster::ColorView view;
  view.pixels = const_cast<uint8_t*>(dump->rgba.data());
  view.width = std::min(dump->width, 800);
  view.height = std::min(dump->height, 600);
  view.stride_bytes = dump->width * 4;
  view.format = raster::PixelFormat::kRgba8888;
  const std::optional<hmd::Eye> eye = hmd::read_sync_code(view);
  ASSERT_TRUE(eye.has_value()) << "no sync code in the dump";
  const platform::RgbaImage& expected = frames[*eye == hmd::Eye::kLeft ? 0 : 1];
  EXPECT_EQ(check_dump_against("run-kms-fs-5dt", 800, 600, placed(expected, 0, 800)), "");
}

}  // namespace
}  // namespace gazelight::hil
