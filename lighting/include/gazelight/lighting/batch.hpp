// Per-vertex lighting of many vertices at once, from structure-of-arrays input.
//
// Usage, once per frame:   PreparedLighting prepared;  prepared.prepare(surface, eye_lights);
// then per object:         light_vertices(prepared, path, normal_transform, in, out).
// Every path (float in lanes, its scalar reference, integer-only fixed point) takes the same input
// and writes the same output arrays. Nothing is allocated per call; prepare() reuses its buffers after the
// first frame.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/lighting/prepared.hpp"
#include "gazelight/lighting/transform.hpp"
#include "gazelight/lighting/types.hpp"

namespace gazelight::lighting {

enum class Path : uint8_t {
  /// Single-precision float, kLanes vertices at a time in vector lanes (4, or 8 with AVX2): bit for
  /// bit the same output as kFloatScalar. On 32-bit ARM it is kFloatScalar (ARMv7 NEON is not IEEE,
  /// so the lanes would run on scalar VFP, slower than the reference).
  kFloat,
  /// Integer only (fixed_format.hpp): for boards without a fast FPU.
  kFixed,
  /// Single-precision float, one vertex at a time: the reference (the specification of kFloat).
  kFloatScalar,
};

/// The vertices to light, one array per component, all of the same length n.
struct VertexBatch {
  /// Eye-space positions.
  std::span<const float> x, y, z;
  /// Normals before the NormalTransform (object space).
  std::span<const float> nx, ny, nz;
  /// Current colour per vertex; read only when colour material is enabled (then required). The
  /// optional members default to empty, so a brace list may leave them out.
  std::span<const float> r{}, g{}, b{}, a{};
  /// Non-zero for a vertex of a back-facing primitive. Empty: every vertex is front-facing. Only
  /// matters with two-sided lighting (without it back faces are lit like front faces, as in GL).
  std::span<const uint8_t> back_facing{};
};

/// Where the lit colours go: n entries per array, each channel clamped to [0, 1].
struct LitBatch {
  /// Primary colour.
  std::span<float> r, g, b, a;
  /// Secondary colour (the specular sum under GL_SEPARATE_SPECULAR_COLOR, else zero). May be empty
  /// (not written).
  std::span<float> sr{}, sg{}, sb{};
};

/// Validated lighting state with per-light constants for both paths, built once per frame.
class PreparedLighting {
 public:
  /// Validates (validation.hpp; labels "material front", "light 3", ...) and precomputes.
  /// `eye_lights` are in eye space (see light_to_eye). On error the previous state is kept.
  Status prepare(const SurfaceState& surface, std::span<const Light> eye_lights);
  /// Makes room for `lights` lights, so that prepare() with up to that many allocates nothing.
  void reserve(size_t lights);

  const SurfaceState& surface() const { return surface_; }
  size_t light_count() const { return float_lights_.size(); }
  std::span<const detail::FloatLight> float_lights() const { return float_lights_; }
  std::span<const detail::FixedLight> fixed_lights() const { return fixed_lights_; }
  const detail::FixedSurface& fixed_surface() const { return fixed_surface_; }

 private:
  SurfaceState surface_;
  std::vector<detail::FloatLight> float_lights_;
  std::vector<detail::FixedLight> fixed_lights_;
  detail::FixedSurface fixed_surface_;
};

/// Lights every vertex of `in` into `out`. Returns false, writing nothing, when the arrays' lengths
/// disagree (colour arrays are required only with colour material, back_facing and the secondary
/// arrays may be empty).
[[nodiscard]] bool light_vertices(const PreparedLighting& prepared, Path path, const NormalTransform& normals,
                                  const VertexBatch& in, const LitBatch& out);

}  // namespace gazelight::lighting
