// The rendered effect of the view-dependent controllers in the shipped scenes.
#include <glm/gtc/matrix_transform.hpp>

#include "engine_test_support.hpp"
#include "gazelight/engine/head_path.hpp"

namespace gazelight::engine::test {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;

struct BeamFrame {
  double t = 0.0;
  float intensity = 0.0f;
};

/// The lamp's intensity over one orbit for the scene camera, lowest and highest.
std::pair<BeamFrame, BeamFrame> lamp_extremes(FrameLoop& loop, const hmd::Camera& camera) {
  EyeTarget eye(8, 6);
  BeamFrame low{0.0, 1e9f}, high{0.0, -1e9f};
  for (int i = 0; i < 80; ++i) {
    const double t = 0.25 * i;
    loop.update(t);
    loop.render_eye(camera, eye.target(), eye.viewport());
    const float intensity = loop.light_intensity(0);
    if (intensity < low.intensity) low = {t, intensity};
    if (intensity > high.intensity) high = {t, intensity};
  }
  return {low, high};
}

struct BeamRegion {
  double luma = 0.0;  // mean luma of the centre of the image, where the camera sees the lamp
  float flare_strength = 0.0f;
};

BeamRegion beam_region(FrameLoop& loop, const hmd::Camera& camera, double t, bool view_dependent) {
  loop.set_view_dependent(view_dependent);
  loop.update(t);
  EyeTarget eye(kWidth, kHeight);
  loop.render_eye(camera, eye.target(), eye.viewport());
  return {mean_luma(eye.color, kWidth / 2 - 12, kHeight / 2 - 12, kWidth / 2 + 12, kHeight / 2 + 12),
          loop.flare_strength(0)};
}

TEST(Helicopter, BeamRegionBrightensTowardsTheViewerOnlyWithAmplification) {
  auto loop = load_shipped("helicopter.json");
  ASSERT_NE(loop, nullptr);
  hmd::Camera camera = loop->scene().camera.camera(4.0f / 3.0f);
  const double toward_t = lamp_extremes(*loop, camera).second.t;
  // Look at the lamp where it faces the viewer, then find that camera's extremes.
  loop->update(toward_t);
  const glm::vec3 lamp(loop->light_world_position(0, glm::mat4(1.0f)));
  camera.orientation = hmd::look_at_orientation(camera.position, lamp, glm::vec3(0.0f, 1.0f, 0.0f));
  const auto [away, toward] = lamp_extremes(*loop, camera);
  // The scene must actually sweep the lamp over the viewer: near c0 = 5 pointing away, near
  // c0 + c1 + c2 = 16 on the viewer.
  ASSERT_LT(away.intensity, 5.5f);
  ASSERT_GT(toward.intensity, 14.0f);

  const BeamRegion on_away = beam_region(*loop, camera, away.t, true);
  const BeamRegion on_toward = beam_region(*loop, camera, toward.t, true);
  const BeamRegion off_away = beam_region(*loop, camera, away.t, false);
  const BeamRegion off_toward = beam_region(*loop, camera, toward.t, false);
  RecordProperty("on_away", std::to_string(on_away.luma));
  RecordProperty("on_toward", std::to_string(on_toward.luma));
  RecordProperty("off_away", std::to_string(off_away.luma));
  RecordProperty("off_toward", std::to_string(off_toward.luma));
  // Amplified (measured 3.6 -> 239 of 255): the glare saturates the region, the viewer is blinded.
  EXPECT_GT(on_toward.luma, 220.0) << "the amplified lamp on the viewer should blind";
  EXPECT_GT(on_toward.luma - on_away.luma, 200.0);
  EXPECT_GT(on_toward.flare_strength, 12.0f);
  // Standard GL lighting (measured 3.6 -> 36): the lamp's own small glow, nothing blinding.
  EXPECT_LT(std::abs(off_toward.luma - off_away.luma), 40.0)
      << "standard GL lighting should barely change: " << off_away.luma << " -> " << off_toward.luma;
  EXPECT_LT(off_toward.luma, 64.0);
  EXPECT_LE(off_toward.flare_strength, 1.0f);
  // Pointing away the lamp shows no glare, amplified or not; the night scene stays dark there.
  EXPECT_LT(on_away.flare_strength, 0.05f);
  EXPECT_LT(on_away.luma, 40.0);
}

}  // namespace
}  // namespace gazelight::engine::test

namespace gazelight::engine::test {
namespace {

/// The screen rectangle of the TV (its grid's corners projected), shrunk by a margin so that edge
/// pixels shared with the frame do not count.
struct PixelBox {
  int x0, y0, x1, y1;
};

PixelBox projected_box(const FrameLoop& loop, const hmd::Camera& camera, const std::string& object, int width,
                       int height, int margin) {
  const int node = loop.graph().find(object);
  const glm::mat4 mvp =
      camera.projection_matrix() * camera.view_matrix() * loop.graph().world(static_cast<size_t>(node));
  const scene::Mesh& mesh = loop.scene().meshes[loop.scene().objects[static_cast<size_t>(node)].mesh];
  PixelBox box{width, height, 0, 0};
  for (const glm::vec3& p : mesh.positions) {
    const glm::vec4 clip = mvp * glm::vec4(p, 1.0f);
    const int x = static_cast<int>((clip.x / clip.w * 0.5f + 0.5f) * static_cast<float>(width));
    const int y = static_cast<int>((0.5f - clip.y / clip.w * 0.5f) * static_cast<float>(height));
    box = {std::min(box.x0, x), std::min(box.y0, y), std::max(box.x1, x), std::max(box.y1, y)};
  }
  return {box.x0 + margin, box.y0 + margin, box.x1 - margin, box.y1 - margin};
}

TEST(TvRoom, WallsDarkenAndTheScreenKeepsItsPixels) {
  auto loop = load_shipped("tv-room.json");
  ASSERT_NE(loop, nullptr);
  const hmd::Camera camera = loop->scene().camera.camera(4.0f / 3.0f);
  EyeTarget on(kWidth, kHeight), off(kWidth, kHeight);
  loop->update(0.0);
  loop->set_view_dependent(true);
  loop->render_eye(camera, on.target(), on.viewport());
  EXPECT_GT(loop->head_lamp_intensity(), 1.0f) << "the TV is in view, the head lamp must be on";
  loop->set_view_dependent(false);
  loop->render_eye(camera, off.target(), off.viewport());
  EXPECT_EQ(loop->head_lamp_intensity(), 0.0f);

  const PixelBox tv = projected_box(*loop, camera, "tv_screen", kWidth, kHeight, 3);
  ASSERT_GT(tv.x1 - tv.x0, 10);
  ASSERT_GT(tv.y1 - tv.y0, 5);
  int differing = 0;
  for (int y = tv.y0; y < tv.y1; ++y) {
    for (int x = tv.x0; x < tv.x1; ++x) {
      const raster::Rgba8 a = on.color.pixel(x, y), b = off.color.pixel(x, y);
      differing += (a.r != b.r || a.g != b.g || a.b != b.b) ? 1 : 0;
    }
  }
  EXPECT_EQ(differing, 0) << "the luminous TV screen is unlit: the head lamp must not change it";
  // Back wall above the TV, and the whole frame outside the TV.
  const double wall_on = mean_luma(on.color, tv.x0, 0, tv.x1, tv.y0 - 8);
  const double wall_off = mean_luma(off.color, tv.x0, 0, tv.x1, tv.y0 - 8);
  EXPECT_LT(wall_on, 0.8 * wall_off) << "walls should darken: " << wall_off << " -> " << wall_on;
  EXPECT_GT(wall_off, 20.0) << "the wall must be visibly lit without the head lamp";
}

}  // namespace
}  // namespace gazelight::engine::test
