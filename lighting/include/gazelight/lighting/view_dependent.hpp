// View-dependent light controllers (the paper's Figures 1, 2 and 4; restated with every open choice
// fixed in docs/view-dependent-lighting.md).
//
// Each controller kind is evaluated as one pass over structure-of-arrays data: positions,
// directions and parameters in separate arrays, results written to caller-owned arrays. Nothing is
// allocated and nothing compounds across frames: every result is a function of the base
// parameters and the eye's camera only.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace gazelight::lighting {

/// The eye a frame is rendered for, in world space.
struct ViewerCamera {
  glm::vec3 position{0.0f};
  /// Unit view direction.
  glm::vec3 direction{0.0f, 0.0f, -1.0f};
  /// World → camera space (camera looks down −z).
  glm::mat4 view{1.0f};
  /// Camera space → clip space (used only for the luminous objects' visibility test).
  glm::mat4 projection{1.0f};
};

/// Default foveal radius of the gaze factor: tan(7.5°), the 15° high-acuity disc.
inline constexpr float kDefaultDscMin = 0.13165249758739583f;

enum class GazeLightKind : unsigned char { kDirectional, kPoint, kSpot };

/// Lights magnified in the gaze (controller 1), one entry per light in every array.
struct GazeLightsView {
  std::span<const GazeLightKind> kind;
  /// World positions (unused for directional lights).
  std::span<const float> position_x, position_y, position_z;
  /// Unit world directions the light shines along (unused for point lights).
  std::span<const float> direction_x, direction_y, direction_z;
  std::span<const float> gain;
  std::span<const float> dsc_min;
};

/// Outputs of controller 1: the normalised gaze factor and the intensity multiplier 1 + gain·factor.
struct GazeResultsView {
  std::span<float> factor;
  std::span<float> intensity;
};

/// Beam lamps (controller 2): the helicopter projector.
struct BeamLampsView {
  std::span<const float> position_x, position_y, position_z;
  /// Unit world beam directions.
  std::span<const float> direction_x, direction_y, direction_z;
  std::span<const float> dist_min, dist_max;
  std::span<const float> c0, c1, c2;
};

struct BeamResultsView {
  std::span<float> distance_term;  // D
  std::span<float> angle_term;     // A
  std::span<float> intensity;      // c0 + c1·D + c2·A
};

/// Luminous objects (controller 3): rectangles that feed one shared negative head lamp.
struct LuminousObjectsView {
  std::span<const float> center_x, center_y, center_z;
  /// Unit world normals (the side the object shines towards).
  std::span<const float> normal_x, normal_y, normal_z;
  /// Half width (along the horizontal axis) and half height of the rectangle.
  std::span<const float> half_width, half_height;
  std::span<const float> c1;
};

/// Default parameters (the paper's useful values).
inline constexpr float kDefaultBeamDistMin = 1.0f;
inline constexpr float kDefaultBeamDistMax = 10.0f;
inline constexpr float kDefaultBeamC0 = 5.0f;
inline constexpr float kDefaultBeamC1 = 5.0f;
inline constexpr float kDefaultBeamC2 = 6.0f;
inline constexpr float kDefaultLuminousC1 = 5.0f;
inline constexpr float kDefaultGazeGain = 1.0f;

/// dot⁺(a, b) = clamp(a·b, 0, 1).
float positive_dot(const glm::vec3& a, const glm::vec3& b);

/// Distance from the view axis as the tangent of the angle to it: hypot(x, y) / −z in camera
/// space. Returns a negative value for points beside or behind the viewer (z >= 0).
float distance_to_screen_centre(const glm::mat4& view, const glm::vec3& world_position);

/// Controller 1 over every light. All spans of `lights` and `results` have the same length.
void evaluate_gaze_lights(const ViewerCamera& camera, const GazeLightsView& lights,
                          const GazeResultsView& results);

/// Controller 2 over every lamp.
void evaluate_beam_lamps(const ViewerCamera& camera, const BeamLampsView& lamps,
                         const BeamResultsView& results);

/// The luminous rectangle's horizontal (width) axis: perpendicular to its normal and world +y, or
/// world +x when the normal is vertical.
glm::vec3 luminous_width_axis(const glm::vec3& normal);

/// True when any part of the rectangle lies inside the camera's view frustum.
bool luminous_object_visible(const ViewerCamera& camera, const glm::vec3& center, const glm::vec3& normal,
                             float half_width, float half_height);

/// Controller 3: the head lamp's intensity, Σ c1·A·D over the visible luminous objects. The lamp's
/// colours are −intensity × its base colour. `visible` (optional, same length) receives each
/// object's visibility.
float evaluate_luminous_objects(const ViewerCamera& camera, const LuminousObjectsView& objects,
                                std::span<unsigned char> visible = {});

/// Owning structure-of-arrays storage for each controller kind, filled once at load time; their
/// views feed the evaluate_* loops. Results live beside the inputs so a frame allocates nothing.
struct GazeLightSet {
  std::vector<GazeLightKind> kind;
  std::vector<float> position_x, position_y, position_z;
  std::vector<float> direction_x, direction_y, direction_z;
  std::vector<float> gain, dsc_min;
  std::vector<float> factor, intensity;

  /// Appends a light; `direction` is normalised here.
  void add(GazeLightKind light_kind, const glm::vec3& position, const glm::vec3& direction, float light_gain,
           float light_dsc_min);
  /// Room for `count` in every array, so that adding that many allocates once.
  void reserve(size_t count);
  size_t size() const { return kind.size(); }
  GazeLightsView inputs() const;
  GazeResultsView results();
};

struct BeamLampSet {
  std::vector<float> position_x, position_y, position_z;
  std::vector<float> direction_x, direction_y, direction_z;
  std::vector<float> dist_min, dist_max, c0, c1, c2;
  std::vector<float> distance_term, angle_term, intensity;

  void add(const glm::vec3& position, const glm::vec3& direction, float lamp_dist_min, float lamp_dist_max,
           float lamp_c0, float lamp_c1, float lamp_c2);
  /// Room for `count` in every array, so that adding that many allocates once.
  void reserve(size_t count);
  size_t size() const { return position_x.size(); }
  BeamLampsView inputs() const;
  BeamResultsView results();
};

struct LuminousObjectSet {
  std::vector<float> center_x, center_y, center_z;
  std::vector<float> normal_x, normal_y, normal_z;
  std::vector<float> half_width, half_height, c1;
  std::vector<unsigned char> visible;

  void add(const glm::vec3& center, const glm::vec3& normal, float object_half_width,
           float object_half_height, float object_c1);
  /// Room for `count` in every array, so that adding that many allocates once.
  void reserve(size_t count);
  size_t size() const { return center_x.size(); }
  LuminousObjectsView inputs() const;
};

}  // namespace gazelight::lighting
