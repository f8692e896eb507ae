// Draws a Scene into a RenderTarget with the rasterizer: the scene's own camera and transforms, its
// lights fixed in the world (no scene graph or view-dependent lighting: engine/frame_loop.hpp adds
// those). Objects are drawn in the order of draw_order.hpp, each through object_draw.hpp.
//
// All memory is allocated by the constructor; render() allocates nothing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "gazelight/hmd/camera.hpp"
#include "gazelight/lighting/batch.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gazelight/scene/draw_order.hpp"
#include "gazelight/scene/object_draw.hpp"
#include "gazelight/scene/scene.hpp"

namespace gazelight::scene {

class SceneRenderer {
 public:
  /// Keeps a reference to `scene`, which must outlive the renderer and not change its meshes,
  /// textures or object list.
  explicit SceneRenderer(const Scene& scene);
  /// A temporary scene would dangle.
  explicit SceneRenderer(Scene&&) = delete;

  /// Clears `viewport` of `target` to the background colour and depth 1, then draws every object
  /// as seen by `camera`. The camera's aspect should match the viewport's. Adds to `stats` when
  /// given.
  void render(const hmd::Camera& camera, const raster::RenderTarget& target,
              const raster::PixelRect& viewport, raster::DrawStats* stats = nullptr);

  /// Renders into the whole target.
  void render(const hmd::Camera& camera, const raster::RenderTarget& target,
              raster::DrawStats* stats = nullptr);

  /// Which lighting implementation lights objects with a material (float by default).
  void set_lighting_path(lighting::Path path) { options_.lighting_path = path; }
  /// Which rasterizer fill path draws (vector by default; every path gives the same bits).
  void set_fill_path(raster::FillPath path) { options_.fill_path = path; }

  /// The order of the last render() call (opaque objects, then blended ones back to front).
  std::span<const DrawItem> last_draw_order() const { return draw_order_.last(); }

 private:
  const Scene& scene_;
  std::vector<glm::mat4> model_matrices_;
  /// World-space centre of each object's bounding box.
  DrawOrder draw_order_;
  ObjectDrawer drawer_;
  ObjectDrawOptions options_;
  /// The scene's lights in the current camera's eye space.
  std::vector<lighting::Light> eye_lights_;
};

}  // namespace gazelight::scene
