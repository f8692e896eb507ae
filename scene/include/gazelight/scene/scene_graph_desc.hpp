// The scene file's "scene_graph" section (docs/scene-format.md, "Scene graph"): node parents and
// animation, light attachments and view-dependent controllers, luminous objects, the negative head
// lamp, visible beams and the scripted head path. Parsed by load_scene_graph(); the engine module
// turns it into a running scene graph.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gazelight/core/result.hpp"
#include "gazelight/scene/scene.hpp"
#include "gazelight/scene/transform.hpp"

namespace gazelight::scene {

/// Circular motion of a node's origin around `centre` in the horizontal plane, evaluated from t:
/// angle = phase + 360°·t/period, position = centre + (r·cos, height, −r·sin): counter-clockwise
/// seen from above, clockwise with a negative period.
struct OrbitAnimation {
  glm::vec3 centre{0.0f};
  float radius = 1.0f;
  float period_s = 10.0f;
  float height = 0.0f;
  float phase_deg = 0.0f;
};

/// Rotation about `axis` (node-local), angle = phase + 360°·t/period.
struct SpinAnimation {
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
  float period_s = 10.0f;
  float phase_deg = 0.0f;
};

/// A back-and-forth rotation about `axis` (node-local), angle = amplitude·sin(phase + 360°·t/period):
/// a searchlight panning or tilting on its mount.
struct SwingAnimation {
  glm::vec3 axis{1.0f, 0.0f, 0.0f};
  float amplitude_deg = 0.0f;
  float period_s = 10.0f;
  float phase_deg = 0.0f;
};

/// A node: an object of the scene (by name) or a group node of its own (name not an object's).
struct NodeDesc {
  std::string name;
  /// "world" or another node's name.
  std::string parent = "world";
  /// Group nodes only (objects keep their own "transform").
  Transform transform;
  std::optional<OrbitAnimation> orbit;
  std::optional<SpinAnimation> spin;
  std::optional<SwingAnimation> swing;
  /// e.g. "/scene_graph/nodes/2", for messages.
  std::string json_path;
};

enum class ControllerType : unsigned char { kNone, kGaze, kBeam };

/// One scene light's attachment and controller ("lights": [{ "light": i, ... }]).
struct LightAttachmentDesc {
  int light = 0;
  /// "world", "head" or a node name. The light's position and direction are in that space.
  std::string parent = "world";
  ControllerType controller = ControllerType::kNone;
  float gain = 1.0f;
  float dsc_min = 0.13165249758739583f;
  float dist_min = 1.0f, dist_max = 10.0f, c0 = 5.0f, c1 = 5.0f, c2 = 6.0f;
  std::string json_path;
};

/// An object drawn unlit that feeds the head lamp (its rectangle: its grid primitive, transformed).
struct LuminousDesc {
  std::string object;
  float c1 = 5.0f;
  std::string json_path;
};

/// The one negative spot light on the head, along the view direction.
struct HeadLampDesc {
  glm::vec4 diffuse{0.3f, 0.3f, 0.3f, 1.0f};
  glm::vec4 ambient{0.05f, 0.05f, 0.05f, 1.0f};
  float spot_cutoff_deg = 90.0f;
  float spot_exponent = 0.0f;
};

/// A visible beam (e.g. a cone mesh) whose colour is its own colour × the beam light's intensity.
struct BeamVisualDesc {
  std::string object;
  int light = 0;
  std::string json_path;
};

/// The glare of a bright lamp seen by the viewer: a camera-facing additive glow at a positional
/// light, drawn after the scene, unlit and without depth writes. Its strength is the light's
/// intensity (controller result, 1 with standard lighting) × how squarely the lamp faces the eye ×
/// how much of the lamp is unoccluded; the glow profile is strength·gain / (1 + (θ/core)²) at θ
/// degrees from the lamp, clamped per channel, so a stronger lamp saturates a wider disc.
struct FlareDesc {
  int light = 0;
  glm::vec3 color{1.0f, 0.95f, 0.85f};
  float gain = 1.0f;
  /// Angular radius (degrees) where the profile is at half strength.
  float core_deg = 1.0f;
  /// Angular radius (degrees) of the glow mesh; the profile is faded to 0 there.
  float radius_deg = 30.0f;
  /// Facing factor for a spot light: dot⁺(spot direction, unit(eye − lamp))^facing_exponent.
  float facing_exponent = 4.0f;
  /// Thin radial streaks (0 for none) and their angular length at strength 1 (grows as √strength).
  int rays = 0;
  float ray_length_deg = 6.0f;
  std::string json_path;
};

struct SceneGraphDesc {
  std::vector<NodeDesc> nodes;
  std::vector<LightAttachmentDesc> lights;
  std::vector<LuminousDesc> luminous;
  std::optional<HeadLampDesc> head_lamp;
  std::vector<BeamVisualDesc> beams;
  std::vector<FlareDesc> flares;
  /// Head trace file (resolved against the scene file's directory), or empty.
  std::string head_path;
  /// Seconds of the head path to play (default: the trace's length, or 10).
  std::optional<float> duration_s;
};

/// Reads the "scene_graph" section of the scene file `path` (an empty description when absent).
/// Names are checked by the engine (which knows the object list); here only types and ranges, with
/// errors "<file>: <JSON pointer>: <what>".
Result<SceneGraphDesc> load_scene_graph(const std::string& path);
Result<SceneGraphDesc> parse_scene_graph(const std::string& text, const std::string& path);

}  // namespace gazelight::scene
