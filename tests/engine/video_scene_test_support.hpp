// A scene with a live video TV for the video-texture tests: a 2 × 1.5 luminous grid facing the
// camera straight on (so its A·D term is 1 and the head lamp is exactly c1 × brightness), a lit
// wall behind it and a second, image-less object sharing nothing.
#pragma once

#include <memory>
#include <string>

#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/scene/scene_loader.hpp"

namespace gazelight::engine::test {

inline constexpr float kVideoTvC1 = 5.0f;

inline std::string video_scene_text(const std::string& tv_texture) {
  return R"({"camera": {"position": [0, 0, 3], "target": [0, 0, 0], "fov_y_deg": 60},
  "lights": [{"position": [0, 0, 1, 0]}],
  "objects": [
    {"name": "tv", "primitive": {"type": "grid", "size": [2, 1.5]}, "transform": {"rotate_deg": [90, 0, 0]},
     "texture": )" +
         tv_texture + R"(},
    {"name": "wall", "primitive": {"type": "grid", "size": [8, 8]},
     "transform": {"translate": [0, 0, -1], "rotate_deg": [90, 0, 0]},
     "material": {"diffuse": [0.8, 0.8, 0.8, 1]}}],
  "scene_graph": {"luminous": [{"object": "tv", "c1": 5}], "head_lamp": {}}})";
}

inline Result<std::unique_ptr<FrameLoop>> make_video_scene(
    const std::string& tv_texture = R"("v4l2:/dev/video7")") {
  const std::string text = video_scene_text(tv_texture);
  Result<scene::Scene> scene = scene::parse_scene(text, "video-test.json");
  if (!scene.ok()) return scene.error();
  Result<scene::SceneGraphDesc> desc = scene::parse_scene_graph(text, "video-test.json");
  if (!desc.ok()) return desc.error();
  return FrameLoop::create(std::move(scene.value()), desc.value());
}

}  // namespace gazelight::engine::test
