// Foveated eyes (engine/foveated_eye.hpp): inside the inset (less its seam) the pixels are exactly
// those of a full-resolution render of the same frame; the periphery is close to it; the settings
// parse with clear errors.
#include <gtest/gtest.h>

#include <cmath>

#include "engine_test_support.hpp"
#include "gazelight/engine/foveated_eye.hpp"
#include "gazelight/engine/head_path.hpp"

namespace gazelight::engine::test {
namespace {

struct Comparison {
  long inset_pixels = 0;
  long inset_differing = 0;
  double periphery_psnr_db = 0.0;
};

// Frame `t` of `scene` at 320×240, full resolution and foveated (separate loops, so each keeps
// its own level-of-detail history), compared inside and outside the inset.
Comparison compare_with_full_render(const std::string& scene, double t, const FoveationSettings& settings) {
  Comparison result;
  auto full = load_shipped(scene);
  auto foveated_loop = load_shipped(scene);
  EXPECT_TRUE(full && foveated_loop);
  if (!full || !foveated_loop) return result;
  const int width = 320;
  const int height = 240;
  EyeTarget reference(width, height, raster::PixelFormat::kXrgb8888);
  EyeTarget eye(width, height, raster::PixelFormat::kXrgb8888);
  full->update(t);
  foveated_loop->update(t);
  const hmd::Camera camera = head_camera(full->head_path().pose(t), full->scene().camera, 4.0f / 3.0f);
  full->render_eye(camera, reference.target(), reference.viewport());
  Result<std::unique_ptr<FoveatedEye>> foveated =
      FoveatedEye::create(width, height, raster::PixelFormat::kXrgb8888, settings);
  EXPECT_TRUE(foveated) << foveated.error().message;
  if (!foveated) return result;
  (*foveated)->render(*foveated_loop, camera, eye.target(), eye.viewport());
  const raster::PixelRect inset = (*foveated)->inset();
  EXPECT_GT(inset.width, 0);
  EXPECT_GT(inset.height, 0);
  EXPECT_LT(inset.width, width);
  const int seam = settings.seam_px;
  double squared_error = 0.0;
  long outside = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const raster::Rgba8 a = reference.color.pixel(x, y);
      const raster::Rgba8 b = eye.color.pixel(x, y);
      const bool interior = x >= inset.x + seam && x < inset.x + inset.width - seam && y >= inset.y + seam &&
                            y < inset.y + inset.height - seam;
      if (interior) {
        ++result.inset_pixels;
        result.inset_differing += (a.r != b.r || a.g != b.g || a.b != b.b) ? 1 : 0;
      } else if (x < inset.x || x >= inset.x + inset.width || y < inset.y || y >= inset.y + inset.height) {
        ++outside;
        for (const int d : {a.r - b.r, a.g - b.g, a.b - b.b}) squared_error += static_cast<double>(d * d);
      }
    }
  }
  const double mse = squared_error / (3.0 * static_cast<double>(outside));
  result.periphery_psnr_db = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
  return result;
}

TEST(FoveatedEye, TheInsetIsTheFullRenderAndThePeripheryIsCloseToIt) {
  // Helicopter at 5 s (no levels of detail), the city at 2 s with its levels on.
  for (const auto& [scene, t] :
       {std::pair<const char*, double>{"helicopter.json", 5.0}, {"city.json", 2.0}}) {
    for (const int divisor : {2, 4}) {
      FoveationSettings settings;
      settings.inset_deg = 20.0f;
      settings.periphery_divisor = divisor;
      const Comparison c = compare_with_full_render(scene, t, settings);
      EXPECT_GT(c.inset_pixels, 1000) << scene;
      EXPECT_EQ(c.inset_differing, 0) << scene << " ÷" << divisor << ": of " << c.inset_pixels;
      EXPECT_GT(c.periphery_psnr_db, divisor == 2 ? 24.0 : 20.0) << scene << " ÷" << divisor;
      std::printf("%s at %.1f s, periphery ÷%d: inset %ld pixels identical; periphery PSNR %.1f dB\n", scene,
                  t, divisor, c.inset_pixels, c.periphery_psnr_db);
    }
  }
}

TEST(FoveatedEye, SettingsParseWithClearErrors) {
  Result<FoveationSettings> plain = parse_foveation("24");
  ASSERT_TRUE(plain) << plain.error().message;
  EXPECT_FLOAT_EQ(plain->inset_deg, 24.0f);
  EXPECT_EQ(plain->periphery_divisor, 2);
  EXPECT_EQ(plain->seam_px, 4);
  Result<FoveationSettings> full = parse_foveation("30:4:8");
  ASSERT_TRUE(full) << full.error().message;
  EXPECT_EQ(full->periphery_divisor, 4);
  EXPECT_EQ(full->seam_px, 8);
  const std::pair<const char*, const char*> bad[] = {
      {"", "expected INSET_DEG"},         {"abc", "expected INSET_DEG"},
      {"20:3", "divisor must be 2 or 4"}, {"0", "inset must be 0 to 170"},
      {"nan", "expected INSET_DEG"},      {"20:2:1.5", "seam must be 0 to 32"},
      {"20:2:4:1", "at most three"},      {"200", "inset must be 0 to 170"},
  };
  for (const auto& [text, expected] : bad) {
    Result<FoveationSettings> parsed = parse_foveation(text);
    ASSERT_FALSE(parsed) << text;
    EXPECT_NE(parsed.error().message.find(expected), std::string::npos)
        << text << ": " << parsed.error().message;
  }
  EXPECT_FALSE(FoveatedEye::create(64, 48, raster::PixelFormat::kRgb565, *plain));
}

}  // namespace
}  // namespace gazelight::engine::test
