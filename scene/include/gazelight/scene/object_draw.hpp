// One scene object turned into what the rasterizer draws for a frame: its vertices in clip space
// with their lit (or given) colours and texture coordinates, and its render state. Every renderer
// of scenes (the scene renderer, the engine's frame loop) draws objects through this one path.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "gazelight/lighting/batch.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/scene/scene.hpp"

namespace gazelight::scene {

/// Per-vertex GL lighting of one object, structure-of-arrays scratch sized at load time.
struct LightingScratch {
  std::vector<float> x, y, z, nx, ny, nz;
  std::vector<float> r, g, b, a, sr, sg, sb;
  std::vector<float> back_r, back_g, back_b, back_a, back_sr, back_sg, back_sb;
  /// The current colour per vertex, for colour material.
  std::vector<float> color_r, color_g, color_b, color_a;
  std::vector<uint8_t> all_back_facing;

  void resize(size_t n);
};

/// Lights vertices [first, first + count) of `mesh` as seen through `modelview` into the same
/// entries of `scratch` (front colours; with `back_faces` also the back colours, for two-sided
/// lighting). Normals are renormalised after the transform (GL_NORMALIZE), since scene objects may
/// be scaled. `prepared` must be prepared for these vertices' material. With colour material the
/// current colour of vertex i is `vertex_colors[i]`, or `color` when `vertex_colors` is empty.
/// Returns false when light_vertices() refused the arrays. Allocates nothing.
bool light_mesh(const lighting::PreparedLighting& prepared, lighting::Path path, const Mesh& mesh,
                size_t first, size_t count, const glm::mat4& modelview, bool back_faces,
                LightingScratch& scratch, std::span<const glm::vec4> vertex_colors = {},
                const glm::vec4& color = glm::vec4(1.0f));

/// An unlit colour at `brightness` (a visible beam follows its lamp's intensity): RGB scaled, alpha
/// scaled and held at 1. Brightness 1 returns the colour as it is.
glm::vec4 scaled_color(const glm::vec4& color, float brightness);

/// How one object is drawn this frame.
struct ObjectDrawOptions {
  lighting::Path lighting_path = lighting::Path::kFloat;
  raster::FillPath fill_path = raster::FillPath::kVector;
  /// False draws an object with a material unlit (luminous objects are light sources).
  bool lighting = true;
  /// Scales the colours of an unlit object (scaled_color()).
  float brightness = 1.0f;
  /// Level of detail of the object's mesh: 0 the mesh itself, k its levels[k − 1] (clamped to the
  /// levels it has). Only the vertices the level uses are lit and transformed.
  int level = 0;
  /// Pixels the draw may touch, within the viewport; null: the whole viewport.
  const raster::PixelRect* scissor = nullptr;
  /// Set: the object is drawn unlit and untextured in this one colour (a diagnostic view).
  const glm::vec4* flat_color = nullptr;
};

/// One draw call: a render state and the triangles (indices into the object's vertices) it draws.
struct DrawCall {
  raster::RenderState state;
  std::span<const uint32_t> indices;
};

/// What to hand the rasterizer for one object, valid until the drawer's next draw(): its vertices
/// and one call per part (one for an object without parts), to be drawn in order.
struct ObjectDraw {
  std::span<const raster::ClipVertex> vertices;
  std::span<const DrawCall> calls;
};

/// Turns a scene's objects into draws, one at a time, in buffers sized for its largest mesh.
class ObjectDrawer {
 public:
  /// Keeps a reference to `scene`, which must outlive the drawer and keep its meshes, textures and
  /// object list (texels may change between frames). Lighting allocates nothing for up to the
  /// scene's lights plus `extra_lights` (e.g. a head lamp).
  explicit ObjectDrawer(const Scene& scene, size_t extra_lights = 0);
  ObjectDrawer(Scene&&, size_t = 0) = delete;

  /// Object `index` with world matrix `model`, seen through `view` and `projection`, drawn into
  /// `viewport` (also the scissor): light() then draw(). Allocates nothing.
  ObjectDraw prepare(uint32_t index, const glm::mat4& model, const glm::mat4& view,
                     const glm::mat4& projection, const raster::PixelRect& viewport,
                     std::span<const lighting::Light> eye_lights, const ObjectDrawOptions& options = {});

  /// Lights object `index` seen through `modelview` with `eye_lights` (the lights in eye space) and
  /// the scene's light model: each part (or the whole object) that has a material, when
  /// `options.lighting` is set; with two-sided lighting also its back colours. Returns whether any
  /// of it is lit (a part whose lighting is refused, which cannot happen for a scene that loaded,
  /// is drawn unlit).
  bool light(uint32_t index, const glm::mat4& modelview, std::span<const lighting::Light> eye_lights,
             const ObjectDrawOptions& options = {});

  /// The draw of object `index`: its vertices in clip space, coloured by the last light() when that
  /// was of this object at this level (two-sided lighting gives back faces the back material's colours;
  /// separate specular adds the secondary colour after texturing), else by its colours at
  /// `options.brightness`.
  ObjectDraw draw(uint32_t index, const glm::mat4& modelview, const glm::mat4& projection,
                  const raster::PixelRect& viewport, const ObjectDrawOptions& options = {});

 private:
  const Scene& scene_;
  std::vector<raster::ClipVertex> vertices_;
  /// One per part of the object with the most parts (at least one).
  std::vector<DrawCall> calls_;
  /// Per part of the last light()'s object: lit.
  std::vector<uint8_t> part_lit_;
  /// The object of the last light() (none yet: the object count) and the level it lit.
  uint32_t lit_object_ = 0;
  int lit_level_ = 0;
  lighting::PreparedLighting prepared_;
  LightingScratch lit_;
};

}  // namespace gazelight::scene
