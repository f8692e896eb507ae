// Draws a Scene into a RenderTarget with the rasterizer.
//
// Draw order: every opaque object (blend off) first, front to back by the distance from the camera
// to the centre of its world-space bounding box when every opaque object is order_independent()
// (hidden pixels are then rejected before shading), else in file order; then every blended object
// (alpha or additive), sorted back to front by the distance from the camera to the centre of its
// world-space bounding box (ties keep file order). Blended objects should usually set
// depth_write false so they do not hide each other.
//
// All memory is allocated by the constructor; render() allocates nothing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gazelight/hmd/camera.hpp"
#include "gazelight/lighting/batch.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gazelight/scene/scene.hpp"

namespace gazelight::scene {

/// One entry of a frame's draw order.
struct DrawItem {
  uint32_t object = 0;
  /// Squared distance from the camera to the object's centre (sorting key of blended objects).
  float distance_squared = 0.0f;
};

/// Sorts blended draws back to front (largest distance first; ties by object index). Allocation-free.
void sort_back_to_front(std::span<DrawItem> items);

/// Sorts opaque draws front to back (smallest distance first; ties by object index), so that the
/// depth test rejects hidden pixels before they are shaded. Allocation-free.
void sort_front_to_back(std::span<DrawItem> items);

/// True when an opaque object's pixels do not depend on its place in the draw order: depth tested
/// with LESS or LEQUAL and written (up to fragments at exactly equal depth). When every opaque object
/// of a scene is, the renderers draw them front to back.
bool order_independent(const ObjectRenderState& state);

/// Per-vertex GL lighting of a frame's lit objects, structure-of-arrays scratch sized at load time.
struct LightingScratch {
  std::vector<float> x, y, z, nx, ny, nz;
  std::vector<float> r, g, b, a, sr, sg, sb;
  std::vector<float> back_r, back_g, back_b, back_a, back_sr, back_sg, back_sb;
  std::vector<uint8_t> all_back_facing;

  void resize(size_t n);
};

/// Lights `mesh` as seen through `modelview` into `scratch` (front colours; with `back_faces` also
/// the back colours, for two-sided lighting). Normals are renormalised after the transform
/// (GL_NORMALIZE), since scene objects may be scaled. `prepared` must be prepared for this object's
/// material. Returns false when light_vertices() refused the arrays. Allocates nothing.
bool light_mesh(const lighting::PreparedLighting& prepared, lighting::Path path, const Mesh& mesh,
                const glm::mat4& modelview, bool back_faces, LightingScratch& scratch);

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
  void set_lighting_path(lighting::Path path) { lighting_path_ = path; }
  /// Which rasterizer fill path draws (vector by default; every path gives the same bits).
  void set_fill_path(raster::FillPath path) { fill_path_ = path; }

  /// The order of the last render() call (opaque objects, then blended ones back to front).
  std::span<const DrawItem> last_draw_order() const { return draw_order_; }

 private:
  void draw_object(uint32_t index, const glm::mat4& view, const glm::mat4& projection,
                   const raster::RenderTarget& target, const raster::PixelRect& viewport,
                   raster::DrawStats* stats);
  /// Lights object `index`'s vertices into scratch_ colours; false when validation failed (then
  /// the object is drawn unlit, which cannot happen for a scene that loaded).
  bool light_object(uint32_t index, const glm::mat4& modelview);

  const Scene& scene_;
  std::vector<glm::mat4> model_matrices_;
  /// World-space centre of each object's bounding box.
  std::vector<glm::vec3> world_centres_;
  std::vector<uint32_t> opaque_objects_;
  /// Every opaque object is order_independent(): they are drawn front to back.
  bool opaque_reorderable_ = true;
  std::vector<uint32_t> blended_objects_;
  std::vector<DrawItem> draw_order_;
  /// Sized for the largest mesh: one frame's transformed vertices of one object.
  std::vector<raster::ClipVertex> scratch_;

  lighting::Path lighting_path_ = lighting::Path::kFloat;
  raster::FillPath fill_path_ = raster::FillPath::kVector;
  /// One per object (used by lit ones): validated, precomputed lighting state, rebuilt per frame
  /// because eye-space light positions move with the camera.
  std::vector<lighting::PreparedLighting> prepared_;
  /// The scene's lights in the current camera's eye space.
  std::vector<lighting::Light> eye_lights_;
  LightingScratch lit_;
};

}  // namespace gazelight::scene
