// A loaded scene: camera, background, meshes, textures and the objects that draw them.
// Produced by load_scene() (scene_loader.hpp), drawn by SceneRenderer (scene_renderer.hpp).
// The format is documented in docs/scene-format.md.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gazelight/hmd/camera.hpp"
#include "gazelight/lighting/types.hpp"
#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/texture.hpp"
#include "gazelight/scene/mesh.hpp"
#include "gazelight/scene/mesh_levels.hpp"
#include "gazelight/scene/transform.hpp"

namespace gazelight::scene {

/// The scene file's camera: a look-at pose and a perspective projection. The aspect ratio is not
/// part of the scene; it comes from the render target.
struct SceneCamera {
  glm::vec3 position{0.0f, 0.0f, 5.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  /// Vertical field of view in degrees, in (0, 180).
  float fov_y_deg = 60.0f;
  float near_plane = 0.1f;
  float far_plane = 100.0f;

  /// The hmd::Camera for a target of the given aspect ratio (width / height).
  hmd::Camera camera(float aspect) const;
};

/// How an object is drawn; the raster::RenderState fields an object controls.
struct ObjectRenderState {
  raster::CullMode cull = raster::CullMode::kBack;
  raster::BlendMode blend = raster::BlendMode::kOff;
  bool depth_test = true;
  raster::DepthFunc depth_func = raster::DepthFunc::kLess;
  bool depth_write = true;
};

/// A texture as an object uses it.
struct TextureBinding {
  /// Index into Scene::textures; −1 when the object is not textured.
  int texture = -1;
  raster::Sampler sampler;
  raster::TexEnv env = raster::TexEnv::kModulate;
  /// Multiplies the mesh's texture coordinates (e.g. 8 repeats a texture 8 times across a grid).
  glm::vec2 uv_scale{1.0f};
};

/// A texture fed by a live video device ("texture": "v4l2:/dev/video0", or {"video": ...}). The
/// loader only records it and gives the texture a mid-grey placeholder of the wanted capture size;
/// loading never opens the device, the application does (engine/video_texture.hpp).
struct VideoTextureSource {
  /// The V4L2 capture node, e.g. "/dev/video0".
  std::string device;
  /// Index into Scene::textures of the placeholder the frames are written into.
  uint32_t texture = 0;
  /// Capture size asked for (the placeholder's size).
  int width = 640;
  int height = 480;
  /// Where it was first named, e.g. "/objects/6/texture", for messages.
  std::string json_path;
};

/// The placeholder texel of a video texture until its first frame: mid grey, opaque.
inline constexpr raster::Rgba8 kVideoPlaceholderTexel{128, 128, 128, 255};

/// One draw of an object whose OBJ file gives its faces several materials: a part of its mesh
/// (Mesh::parts) with its own material and texture.
struct ObjectPart {
  MeshPart range;
  /// The object's "material" when the scene gives one, else the part's MTL material; absent: unlit.
  std::optional<lighting::Material> material;
  /// The object's "texture" when the scene gives one, else the part's map_Kd image (if any).
  TextureBinding texture;
};

struct SceneObject {
  /// Optional, unique within the scene when given (a later scene graph refers to objects by name).
  std::string name;
  /// Where the object was defined, e.g. "/objects/3", for messages.
  std::string json_path;
  /// Index into Scene::meshes (several objects may share one mesh, e.g. the same OBJ file).
  uint32_t mesh = 0;
  Transform transform;
  /// Colour of every vertex (RGBA in [0, 1]) when vertex_colors is empty.
  glm::vec4 color{1.0f};
  /// Per-vertex colours, one per mesh vertex, authored levels' vertices included (the object colour
  /// already multiplied in), or empty.
  std::vector<glm::vec4> vertex_colors;
  TextureBinding texture;
  ObjectRenderState render;
  /// The object's GL material ("material", or the one MTL material its OBJ file uses); absent for
  /// unlit objects. Parsed by lighting_json.hpp.
  std::optional<lighting::Material> material;
  /// GL_COLOR_MATERIAL ("color_material", lit objects only): when enabled, the vertex colours (or
  /// the object colour) replace the tracked material terms.
  lighting::ColorMaterial color_material;
  /// Empty: the whole mesh is drawn with `material` and `texture`. Otherwise one entry per part of a
  /// mesh whose OBJ file uses several materials, drawn in order (`material` and `texture` then
  /// hold what the scene file gave, if anything).
  std::vector<ObjectPart> parts;
};

/// The scene's lights ("lights", positions and directions in world coordinates) and GL light model
/// ("light_model"), parsed by lighting_json.hpp.
struct SceneLighting {
  std::vector<lighting::Light> lights;
  std::optional<lighting::LightModel> light_model;
};

/// Levels of detail ("lod", docs/scene-format.md): how meshes get their levels when the scene
/// loads, and how a frame picks one per object and eye (engine/lod_selection.hpp).
struct LodSettings {
  /// Frames choose a level per object: the file has a top-level "lod" (every mesh of at least
  /// `generation.min_triangles` without authored levels gets generated ones) or an object lists
  /// its own levels (its "lod"; the selection settings then keep their defaults when the top-level
  /// "lod" is absent).
  bool enabled = false;
  MeshLevelOptions generation;
  /// Level k + 1 is used beyond eccentricity_deg[k]: the angle between the gaze and the object's
  /// nearest edge, in degrees (0 when the gaze meets its bounding sphere).
  std::array<float, 3> eccentricity_deg{10.0f, 25.0f, 45.0f};
  /// Level k + 1 is used below radius_px[k]: the radius of the object's bounding sphere on the
  /// eye's image, in pixels.
  std::array<float, 3> radius_px{48.0f, 24.0f, 12.0f};
  /// Levels added to every choice (negative: finer), before clamping to the levels a mesh has.
  int bias = 0;
  /// A level changes only when its bound is passed by this fraction, so a level does not flip
  /// back and forth at a bound while the head is still.
  float hysteresis = 0.15f;
};

struct Scene {
  /// The scene file as it was named to load_scene(); relative asset paths were resolved against
  /// its directory.
  std::string source_path;
  SceneCamera camera;
  /// Colour the target is cleared to (RGBA in [0, 1]).
  glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
  std::vector<Mesh> meshes;
  /// Textures, rows flipped on load so that t = 0 is the bottom of the image (GL's convention).
  std::vector<raster::Texture> textures;
  /// Textures fed by video devices, one per device (objects naming the same device share it).
  std::vector<VideoTextureSource> video_textures;
  std::vector<SceneObject> objects;
  SceneLighting lighting;
  LodSettings lod;

  /// True when the file asks for lighting (lights, a light model, or a material on any object or
  /// object part).
  bool uses_lighting() const;
};

}  // namespace gazelight::scene
