// MJPEG frames: a valid JPEG decodes; truncated, garbage and wrong-size frames are rejected with
// a message saying why, leaving the output untouched.
#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <random>
#include <vector>

#include "gazelight/platform/video_convert.hpp"

namespace gazelight::platform {
namespace {

std::vector<uint8_t> encode_jpeg(int width, int height) {
  std::vector<uint8_t> rgb(static_cast<size_t>(width * height * 3));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      uint8_t* p = &rgb[static_cast<size_t>((y * width + x) * 3)];
      p[0] = static_cast<uint8_t>(x < width / 2 ? 200 : 20);
      p[1] = 90;
      p[2] = static_cast<uint8_t>(y < height / 2 ? 30 : 220);
    }
  }
  std::vector<uint8_t> jpeg;
  const auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  };
  EXPECT_NE(stbi_write_jpg_to_func(append, &jpeg, width, height, 3, rgb.data(), 95), 0);
  return jpeg;
}

TEST(MjpegDecode, ValidFrameDecodesToItsPicture) {
  std::vector<uint8_t> jpeg = encode_jpeg(32, 16);
  jpeg.insert(jpeg.end(), 12, 0);  // drivers may pad after EOI
  std::vector<uint8_t> rgb;
  Status decoded = decode_mjpeg(jpeg, 32, 16, rgb);
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  ASSERT_EQ(rgb.size(), 32u * 16u * 3u);
  // Quadrant colours survive JPEG at quality 95 within a few levels (away from the edges).
  const uint8_t* top_left = &rgb[(4 * 32 + 4) * 3];
  const uint8_t* bottom_right = &rgb[(12 * 32 + 28) * 3];
  EXPECT_NEAR(top_left[0], 200, 8);
  EXPECT_NEAR(top_left[2], 30, 8);
  EXPECT_NEAR(bottom_right[0], 20, 8);
  EXPECT_NEAR(bottom_right[2], 220, 8);
}

void expect_rejected(const std::vector<uint8_t>& jpeg, const std::string& reason, int width = 32,
                     int height = 16) {
  std::vector<uint8_t> rgb(7, 42);
  Status decoded = decode_mjpeg(jpeg, width, height, rgb);
  ASSERT_FALSE(decoded.ok()) << "a corrupt frame (" << reason << ") decoded";
  EXPECT_NE(decoded.error().message.find(reason), std::string::npos) << decoded.error().message;
  EXPECT_EQ(rgb, std::vector<uint8_t>(7, 42)) << "the output must keep the last good frame";
}

TEST(MjpegDecode, TruncatedFramesAreRejected) {
  const std::vector<uint8_t> jpeg = encode_jpeg(32, 16);
  for (size_t keep : {jpeg.size() - 1, jpeg.size() / 2, size_t{200}, size_t{3}}) {
    expect_rejected(std::vector<uint8_t>(jpeg.begin(), jpeg.begin() + static_cast<ptrdiff_t>(keep)),
                    keep < 4 ? "SOI" : "truncated");
  }
  expect_rejected({}, "SOI");
}

TEST(MjpegDecode, GarbageIsRejected) {
  std::mt19937 random(7);
  std::vector<uint8_t> garbage(4096);
  for (uint8_t& b : garbage) b = static_cast<uint8_t>(random());
  garbage[0] = 0x12;
  expect_rejected(garbage, "SOI");
  // Garbage between valid markers: passes the framing checks, fails in the decoder.
  garbage[0] = 0xFF;
  garbage[1] = 0xD8;
  garbage[garbage.size() - 2] = 0xFF;
  garbage[garbage.size() - 1] = 0xD9;
  expect_rejected(garbage, "does not decode");
  // A valid header whose entropy-coded data was overwritten is caught by the size or decode check.
  std::vector<uint8_t> damaged = encode_jpeg(32, 16);
  for (size_t i = 2; i < damaged.size() - 2; ++i) damaged[i] = static_cast<uint8_t>(random());
  expect_rejected(damaged, "does not decode");
}

TEST(MjpegDecode, FrameOfTheWrongSizeIsRejected) {
  expect_rejected(encode_jpeg(32, 16), "the stream is 64x16", 64, 16);
}

}  // namespace
}  // namespace gazelight::platform
