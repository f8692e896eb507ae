// The per-frame loop of a view-dependent scene (docs/view-dependent-lighting.md, "Per frame"):
//   update(t)          scene-graph transforms and animation, from t alone;
//   render_eye(camera) per eye: the light controllers (one SoA loop per kind, against this eye's
//                      camera), the lights moved to eye space with their effective colours
//                      (base × intensity, recomputed every time), per-vertex lighting, rasterization.
// All memory is allocated by create(); update() and render_eye() allocate nothing and throw nothing.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gazelight/core/result.hpp"
#include "gazelight/engine/head_path.hpp"
#include "gazelight/engine/lamp_flare.hpp"
#include "gazelight/engine/lod_selection.hpp"
#include "gazelight/engine/scene_graph.hpp"
#include "gazelight/hmd/camera.hpp"
#include "gazelight/lighting/batch.hpp"
#include "gazelight/lighting/view_dependent.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gazelight/raster/tile_renderer.hpp"
#include "gazelight/scene/draw_order.hpp"
#include "gazelight/scene/object_draw.hpp"
#include "gazelight/scene/scene.hpp"
#include "gazelight/scene/scene_graph_desc.hpp"

namespace gazelight::engine {

/// Where one eye's frame time went, in milliseconds (added to by render_eye()).
struct FrameTimings {
  double controllers_ms = 0.0;
  double lighting_ms = 0.0;
  double raster_ms = 0.0;
  double total_ms() const { return controllers_ms + lighting_ms + raster_ms; }
};

/// Where a scene light is attached.
enum class LightParent : unsigned char { kWorld, kNode, kHead };

/// Tile edge of the binned eye renderers. The fill re-enters once per tile a triangle touches, so
/// larger tiles cost less; 128 still leaves 20 tiles per 640×480 eye for the other eye's thread to
/// take (measured against 64 and 256: docs/performance.md, "What matters for speed").
inline constexpr int kEyeTileSize = 128;

/// How one render_eye() pass draws, for an eye rendered in pieces (foveated_eye.hpp); the defaults
/// draw the whole viewport as one pass.
struct EyePass {
  /// Only these pixels are cleared and drawn (within the viewport); null: the whole viewport.
  const raster::PixelRect* scissor = nullptr;
  /// Which of the loop's two level-of-detail selections this pass uses (each keeps its own
  /// hysteresis): 0 for the eye's full-resolution image, 1 for a low-resolution one of the same
  /// view. Levels are chosen for this pass's viewport.
  int lod_selection = 0;
  /// Objects whose bounding sphere lies entirely beyond this angle from the view axis (as its
  /// tangent squared) are not drawn; 0 draws every object.
  float draw_within_tan_squared = 0.0f;
  /// The lamp flares keep the strengths of the previous pass (whose depth buffer saw the lamps)
  /// instead of testing this pass's depth, which is only valid inside the scissor.
  bool keep_flare_strengths = false;
};

class FrameLoop {
 public:
  /// Loads the scene file (read and parsed once) with its "scene_graph" section and head path.
  static Result<std::unique_ptr<FrameLoop>> load(const std::string& path);
  /// Validates the graph (unknown names, cycles, light indices, luminous objects that are not grids)
  /// and allocates everything a frame needs. Loops created from one shared scene (one per eye) read
  /// it at once from their threads; only texture_for_update() writes to it, between frames.
  static Result<std::unique_ptr<FrameLoop>> create(std::shared_ptr<scene::Scene> scene,
                                                   const scene::SceneGraphDesc& desc);
  /// The same for a scene of its own.
  static Result<std::unique_ptr<FrameLoop>> create(scene::Scene scene, const scene::SceneGraphDesc& desc);

  /// Rasterizes through tile binning (raster/tile_renderer.hpp) on `threads` threads in total: the
  /// calling thread and threads − 1 persistent workers filling tiles of the eye in parallel. The
  /// frames are bit-identical for every count. create() sets 1 (binned, calling thread only). Not
  /// for the frame loop itself: it allocates. Fails, leaving the previous setting, when `threads`
  /// is outside 1 .. raster::kMaxRenderThreads or a thread cannot be started. `helpers` threads
  /// from outside may join its flushes through tile_renderer().help_fill() (EyeWorkers' other eye).
  /// `tile_size`: the tiles' edge in pixels (raster::TileRendererOptions::tile_size).
  Status set_render_threads(int threads, int helpers = 0, int tile_size = kEyeTileSize);
  int render_threads() const;
  /// The renderer the binned path draws through (replaced by set_render_threads()).
  raster::TileRenderer& tile_renderer() { return *tiles_; }
  const raster::TileRenderer& tile_renderer() const { return *tiles_; }
  /// Off: every draw call is rasterized at once with draw_triangles() (the reference; one thread,
  /// whatever set_render_threads() said). On (the default after create()): binned.
  void set_tile_binning(bool enabled) { tile_binning_ = enabled; }
  bool tile_binning() const { return tile_binning_; }

  /// Off: standard GL lighting (every controller intensity 1, no head lamp), for comparisons.
  void set_view_dependent(bool enabled) { view_dependent_ = enabled; }
  bool view_dependent() const { return view_dependent_; }

  /// Levels of detail (engine/lod_selection.hpp): on after create() when the scene has "lod";
  /// off draws every object at full detail.
  void set_level_of_detail(bool enabled) {
    for (LodSelector& selector : lod_) selector.set_enabled(enabled);
  }
  bool level_of_detail() const { return lod_[0].enabled(); }
  /// On (the default): objects whose bounding sphere lies wholly outside the eye's view frustum
  /// are not lit, transformed or drawn (LodSelector::cull_outside_view(); the image is the same).
  void set_cull_outside_view(bool enabled) { cull_outside_view_ = enabled; }
  bool cull_outside_view() const { return cull_outside_view_; }
  /// On: every object is drawn unlit in the colour of its level of detail (level_colour()), to see
  /// the levels; off (the default): as the scene says.
  void set_level_colours(bool enabled) { level_colours_ = enabled; }
  /// The colour set_level_colours() draws level `level` in: 0 green, 1 yellow, 2 orange, 3 red;
  /// −1 (a mesh without levels) grey.
  static const glm::vec4& level_colour(int level);
  /// The level object `object` was drawn at in the last render_eye() with selection `selection`
  /// (EyePass::lod_selection), and that pass's counts.
  int object_level(uint32_t object, int selection = 0) const {
    return lod_[static_cast<size_t>(selection)].level(object);
  }
  const LodCounts& last_lod_counts(int selection = 0) const {
    return lod_counts_[static_cast<size_t>(selection)];
  }
  /// Evaluates the scene graph at t seconds.
  void update(double t);

  /// Renders `viewport` of `target` as seen by `camera` (clears it first). Adds to `timings`.
  void render_eye(const hmd::Camera& camera, const raster::RenderTarget& target,
                  const raster::PixelRect& viewport, FrameTimings* timings = nullptr,
                  raster::DrawStats* stats = nullptr, const EyePass& pass = {});

  const scene::Scene& scene() const { return scene_; }
  const SceneGraph& graph() const { return graph_; }
  const HeadPath& head_path() const { return head_path_; }
  /// Seconds the scene's head path (or "duration") lasts.
  double duration_s() const { return duration_s_; }

  /// Results of the last render_eye(): the intensity multiplier of scene light `light` (1 without
  /// a controller), and the head lamp's intensity (Σ c1·A·D).
  float light_intensity(size_t light) const { return intensity_[light]; }
  float head_lamp_intensity() const { return head_lamp_intensity_; }
  /// The factor an unlit object's colours were drawn at in the last render_eye(): a visible beam's
  /// lamp intensity, 1 for every other object.
  float object_brightness(uint32_t object) const {
    const int beam = beam_of_object_[object];
    return beam >= 0 ? intensity_[static_cast<size_t>(beam)] : 1.0f;
  }

  /// Live textures (engine/video_texture.hpp): scene texture `index`, to rewrite its texels between
  /// frames (never while an eye renders); replacing it with another size is for setup only. Shared
  /// by every loop of the same scene: one write updates every eye.
  raster::Texture& texture_for_update(size_t index) { return scene_.textures[index]; }
  /// True when scene object `object` is one of the scene graph's luminous objects.
  bool is_luminous(uint32_t object) const { return luminous_[object] != 0; }
  /// Scales luminous object `object`'s c1 by `brightness` (a video frame's mean luminance, 0..1) from
  /// the next render_eye() on; 1 restores the scene file's c1. Ignored for other objects. No allocation.
  void set_luminous_brightness(uint32_t object, float brightness);
  /// Strength of flare `flare` in the last render_eye(): its light's intensity × facing ×
  /// unoccluded fraction (0 when it was not drawn).
  float flare_strength(size_t flare) const { return flare_strength_[flare]; }
  /// World position (w = 0: direction) and spot direction of a scene light for `camera_world`
  /// (the camera → world matrix, used by head-attached lights), after update().
  glm::vec4 light_world_position(size_t light, const glm::mat4& camera_world) const;
  glm::vec3 light_world_direction(size_t light, const glm::mat4& camera_world) const;

 private:
  FrameLoop(std::shared_ptr<scene::Scene> scene, SceneGraph graph, HeadPath head_path);
  Status configure(const scene::SceneGraphDesc& desc);
  void run_controllers(const hmd::Camera& camera, const glm::mat4& view);
  void draw_object(uint32_t object, const glm::mat4& view, const glm::mat4& projection,
                   const raster::RenderTarget& target, const raster::PixelRect& viewport,
                   const raster::PixelRect& scissor, FrameTimings& timings, raster::DrawStats* stats);
  // Draws through the tile renderer when binning, else at once.
  void rasterize(const raster::RenderState& state, std::span<const raster::ClipVertex> vertices,
                 std::span<const uint32_t> indices, const raster::RenderTarget& target,
                 raster::DrawStats* stats);
  void draw_flares(const hmd::Camera& camera, const glm::mat4& view, const glm::mat4& projection,
                   const raster::RenderTarget& target, const raster::PixelRect& viewport,
                   const raster::PixelRect& scissor, bool keep_strengths, raster::DrawStats* stats);
  const glm::mat4& parent_world(size_t light, const glm::mat4& camera_world) const;

  std::shared_ptr<scene::Scene> shared_scene_;
  scene::Scene& scene_;  // *shared_scene_
  SceneGraph graph_;
  HeadPath head_path_;
  double duration_s_ = 10.0;
  bool view_dependent_ = true;
  bool tile_binning_ = true;
  bool cull_outside_view_ = true;
  std::unique_ptr<raster::TileRenderer> tiles_;

  // Per scene light: attachment, controller slot (index into its set, −1 none).
  std::vector<LightParent> light_parent_kind_;
  std::vector<int> light_parent_node_;
  std::vector<int> gaze_slot_, beam_slot_;
  std::vector<float> intensity_;
  lighting::GazeLightSet gaze_;
  std::vector<uint32_t> gaze_light_;  // scene light of each gaze slot
  lighting::BeamLampSet beams_;
  std::vector<uint32_t> beam_light_;

  // Luminous objects and the head lamp.
  std::vector<uint8_t> luminous_;  // per object
  std::vector<uint32_t> luminous_object_;
  /// Local bounds of each luminous object's mesh (its rectangle before the transform).
  std::vector<scene::Bounds> luminous_bounds_;
  lighting::LuminousObjectSet luminous_set_;
  std::vector<float> luminous_c1_;  // the scene file's c1 of each, before set_luminous_brightness()
  bool has_head_lamp_ = false;
  lighting::Light head_lamp_base_;
  float head_lamp_intensity_ = 0.0f;

  // Visible beams: per object, the scene light whose intensity scales its colour (−1 none).
  std::vector<int> beam_of_object_;

  // Lamp flares (glare at bright lamps), drawn after everything else.
  std::vector<LampFlare> flares_;
  std::vector<float> flare_strength_;

  // Per-frame scratch, sized by create().
  glm::mat4 camera_world_{1.0f};
  std::vector<lighting::Light> eye_lights_;
  scene::DrawOrder draw_order_;
  scene::ObjectDrawer drawer_;
  std::array<LodSelector, 2> lod_;  // EyePass::lod_selection
  std::array<LodCounts, 2> lod_counts_;
  size_t lod_pass_ = 0;  // the selection of the pass being drawn
  bool level_colours_ = false;
};

}  // namespace gazelight::engine
