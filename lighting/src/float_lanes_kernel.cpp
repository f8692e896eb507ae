// The float lighting kernel in vector lanes: float_kernel.cpp's equations for kLanes vertices at
// once, with the same IEEE operations in the same order per lane (no FMA: -ffp-contract=off), so
// every output matches the scalar reference bit for bit. Per-vertex branches of the reference become
// selects that keep the old value where the reference skips a term (adding a zero would turn −0 into
// +0); std::pow, which has no exact vector form, runs lane by lane for the lanes that need it.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>

#include "gazelight/core/simd.hpp"
#include "kernels.hpp"

namespace gazelight::lighting::detail {
namespace {

using simd::F32;
using simd::kLanes;
using Mask = simd::I32;  // comparison results: all bits set where true

using simd::any;

/// v in every lane (simd::splat() keeps −0.0, as the reference does).
F32 broadcast(float v) {
  return simd::splat(v);
}

struct Vec3Lanes {
  F32 x, y, z;
};

Vec3Lanes broadcast(const glm::vec3& v) {
  return {broadcast(v.x), broadcast(v.y), broadcast(v.z)};
}
Vec3Lanes operator+(const Vec3Lanes& a, const Vec3Lanes& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec3Lanes operator-(const Vec3Lanes& a, const Vec3Lanes& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec3Lanes operator-(const Vec3Lanes& a) {
  return {-a.x, -a.y, -a.z};
}
Vec3Lanes operator*(const Vec3Lanes& a, const Vec3Lanes& b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}
/// glm's scalar · vector (scalar on the left, as in the reference).
Vec3Lanes operator*(F32 s, const Vec3Lanes& v) {
  return {s * v.x, s * v.y, s * v.z};
}
Vec3Lanes select(Mask mask, const Vec3Lanes& if_true, const Vec3Lanes& if_false) {
  return {mask ? if_true.x : if_false.x, mask ? if_true.y : if_false.y, mask ? if_true.z : if_false.z};
}
/// glm::dot: (a.x·b.x + a.y·b.y) + a.z·b.z.
F32 dot(const Vec3Lanes& a, const Vec3Lanes& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
/// glm::clamp(x, 0, 1) = min(max(x, 0), 1) with glm's (x < y) ? y : x and (y < x) ? y : x, so NaN
/// passes through as in the reference.
F32 clamp_unit(F32 v) {
  const F32 zero{};
  const F32 one = broadcast(1.0f);
  const F32 low = v < zero ? zero : v;
  return one < low ? one : low;
}
Vec3Lanes clamp_unit(const Vec3Lanes& v) {
  return {clamp_unit(v.x), clamp_unit(v.y), clamp_unit(v.z)};
}

/// unit_or_zero() of float_kernel.cpp: v / length(v), or zero where the length is not positive.
Vec3Lanes unit_or_zero_lanes(const Vec3Lanes& v) {
  const F32 length = simd::sqrt_of(dot(v, v));
  const Vec3Lanes unit{v.x / length, v.y / length, v.z / length};
  return select(length > 0.0f, unit, Vec3Lanes{});
}

/// power() of float_kernel.cpp (max(x, 0)^e, 0^0 = 1) in the lanes set in `needed` (others 0).
F32 power_lanes(F32 x, F32 exponent, Mask needed) {
  F32 result{};
  for (size_t k = 0; k < kLanes; ++k) {
    if (needed[k] == 0) continue;
    if (exponent[k] == 0.0f) {
      result[k] = 1.0f;
    } else {
      result[k] = x[k] > 0.0f ? std::pow(x[k], exponent[k]) : 0.0f;
    }
  }
  return result;
}

struct FaceLanes {
  Vec3Lanes ambient, diffuse, specular, emission;
  F32 alpha, shininess;
};

/// face_terms() of float_kernel.cpp for one face, with the lanes' current colours.
FaceLanes face_lanes(const SurfaceState& surface, bool back, const Vec3Lanes& color, F32 color_alpha) {
  const MaterialFace& face = back ? surface.material.back : surface.material.front;
  FaceLanes t{broadcast(glm::vec3(face.ambient)),  broadcast(glm::vec3(face.diffuse)),
              broadcast(glm::vec3(face.specular)), broadcast(glm::vec3(face.emission)),
              broadcast(face.diffuse.a),           broadcast(face.shininess)};
  apply_color_material(surface.color_material, back, color, color_alpha, t);
  return t;
}

FaceLanes select(Mask mask, const FaceLanes& a, const FaceLanes& b) {
  return {select(mask, a.ambient, b.ambient),
          select(mask, a.diffuse, b.diffuse),
          select(mask, a.specular, b.specular),
          select(mask, a.emission, b.emission),
          mask ? a.alpha : b.alpha,
          mask ? a.shininess : b.shininess};
}

/// The arrays of a batch: light_group() reads and writes kLanes elements from an offset (a short tail
/// is copied into padded buffers first, so every load and store there has a constant size).
struct Group {
  const float *x, *y, *z, *nx, *ny, *nz, *r, *g, *b, *a;
  const uint8_t* back_facing;                                       // null: all front-facing
  float *out_r, *out_g, *out_b, *out_a, *out_sr, *out_sg, *out_sb;  // secondary may be null
};

/// What every group reads that does not change per vertex, broadcast once per call.
struct Constants {
  bool separate, local_viewer, two_sided, color_material;
  Vec3Lanes model_ambient, column0, column1, column2, viewer_axis;
  // Without colour material the face terms are the same for every vertex.
  FaceLanes uniform_front, uniform_back;
  bool normalize;
};

Constants make_constants(const PreparedLighting& prepared, const NormalTransform& normals,
                         const VertexBatch& in) {
  const SurfaceState& surface = prepared.surface();
  Constants c;
  c.separate = surface.model.color_control == ColorControl::kSeparateSpecular;
  c.local_viewer = surface.model.local_viewer;
  c.two_sided = surface.model.two_side && !in.back_facing.empty();
  c.color_material = surface.color_material.enabled;
  c.model_ambient = broadcast(glm::vec3(surface.model.ambient));
  c.column0 = broadcast(normals.matrix[0]);
  c.column1 = broadcast(normals.matrix[1]);
  c.column2 = broadcast(normals.matrix[2]);
  c.viewer_axis = {F32{}, F32{}, broadcast(1.0f)};  // glm::vec3(0, 0, 1)
  const Vec3Lanes white = broadcast(glm::vec3(1.0f));
  c.uniform_front = face_lanes(surface, false, white, broadcast(1.0f));
  c.uniform_back = face_lanes(surface, true, white, broadcast(1.0f));
  c.normalize = normals.normalize;
  return c;
}

void light_group(const PreparedLighting& prepared, const Constants& c, const Group& arrays, size_t first) {
  const SurfaceState& surface = prepared.surface();
  // Absent arrays (colours without colour material, back-facing flags, secondary) stay null: an
  // offset from a null pointer is undefined behaviour even if never read.
  const auto at = [first](auto* array) { return array == nullptr ? array : array + first; };
  const Group in{at(arrays.x),      at(arrays.y),     at(arrays.z),           at(arrays.nx),
                 at(arrays.ny),     at(arrays.nz),    at(arrays.r),           at(arrays.g),
                 at(arrays.b),      at(arrays.a),     at(arrays.back_facing), at(arrays.out_r),
                 at(arrays.out_g),  at(arrays.out_b), at(arrays.out_a),       at(arrays.out_sr),
                 at(arrays.out_sg), at(arrays.out_sb)};
  const Vec3Lanes vertex{simd::load(in.x), simd::load(in.y), simd::load(in.z)};
  const F32 nx = simd::load(in.nx);
  const F32 ny = simd::load(in.ny);
  const F32 nz = simd::load(in.nz);
  // glm's mat3 · vec3: row r is m[0][r]·x + m[1][r]·y + m[2][r]·z.
  Vec3Lanes normal{c.column0.x * nx + c.column1.x * ny + c.column2.x * nz,
                   c.column0.y * nx + c.column1.y * ny + c.column2.y * nz,
                   c.column0.z * nx + c.column1.z * ny + c.column2.z * nz};
  if (c.normalize) normal = unit_or_zero_lanes(normal);
  Mask back{};
  if (c.two_sided) {
    for (size_t k = 0; k < kLanes; ++k) back[k] = in.back_facing[k] != 0 ? -1 : 0;
    normal = select(back, -normal, normal);
  }
  // The uniform face terms are read in place; only per-vertex ones are built.
  FaceLanes per_vertex;
  const FaceLanes* face_terms = &c.uniform_front;
  if (c.color_material) {
    const Vec3Lanes color{simd::load(in.r), simd::load(in.g), simd::load(in.b)};
    const F32 alpha = simd::load(in.a);
    per_vertex = face_lanes(surface, false, color, alpha);
    if (c.two_sided) per_vertex = select(back, face_lanes(surface, true, color, alpha), per_vertex);
    face_terms = &per_vertex;
  } else if (c.two_sided) {
    per_vertex = select(back, c.uniform_back, c.uniform_front);
    face_terms = &per_vertex;
  }
  const FaceLanes& face = *face_terms;
  const Vec3Lanes to_eye = c.local_viewer ? unit_or_zero_lanes(-vertex) : c.viewer_axis;
  const bool shininess_zero = !any(face.shininess != 0.0f);

  Vec3Lanes ambient_sum{}, diffuse_sum{}, specular_sum{};
  for (const FloatLight& light : prepared.float_lights()) {
    Vec3Lanes to_light = broadcast(light.position);
    F32 scale = broadcast(1.0f);
    if (light.positional) {
      const Vec3Lanes offset = to_light - vertex;
      const F32 distance = simd::sqrt_of(dot(offset, offset));
      const Vec3Lanes unit{offset.x / distance, offset.y / distance, offset.z / distance};
      to_light = select(distance > 0.0f, unit, Vec3Lanes{});
      if (light.attenuated) {
        scale = 1.0f / (broadcast(light.k0) + broadcast(light.k1) * distance +
                        broadcast(light.k2) * distance * distance);
      }
    }
    if (light.spot) {
      const F32 cos_angle = dot(-to_light, broadcast(light.spot_direction));
      const Mask inside = cos_angle > broadcast(light.cos_cutoff);
      const F32 factor = light.spot_exponent == 0.0f
                             ? (inside ? broadcast(1.0f) : F32{})
                             : power_lanes(cos_angle, broadcast(light.spot_exponent), inside);
      scale *= factor;
    }
    ambient_sum = ambient_sum + scale * broadcast(light.ambient);
    const F32 n_dot_l = dot(normal, to_light);
    const Mask lit = n_dot_l > 0.0f;
    if (!any(lit)) continue;
    diffuse_sum = select(lit, diffuse_sum + (scale * n_dot_l) * broadcast(light.diffuse), diffuse_sum);
    const Vec3Lanes half = c.local_viewer     ? unit_or_zero_lanes(to_light + to_eye)
                           : light.positional ? unit_or_zero_lanes(to_light + c.viewer_axis)
                                              : broadcast(light.infinite_half);
    const F32 highlight =
        shininess_zero ? broadcast(1.0f) : power_lanes(dot(normal, half), face.shininess, lit);
    specular_sum = select(lit, specular_sum + (scale * highlight) * broadcast(light.specular), specular_sum);
  }
  Vec3Lanes primary =
      face.emission + face.ambient * (c.model_ambient + ambient_sum) + face.diffuse * diffuse_sum;
  const Vec3Lanes specular = face.specular * specular_sum;
  if (!c.separate) primary = primary + specular;
  primary = clamp_unit(primary);
  simd::store(in.out_r, primary.x);
  simd::store(in.out_g, primary.y);
  simd::store(in.out_b, primary.z);
  simd::store(in.out_a, clamp_unit(face.alpha));
  if (in.out_sr != nullptr) {
    const Vec3Lanes secondary = c.separate ? clamp_unit(specular) : Vec3Lanes{};
    simd::store(in.out_sr, secondary.x);
    simd::store(in.out_sg, secondary.y);
    simd::store(in.out_sb, secondary.z);
  }
}
}  // namespace

void light_float_lanes(const PreparedLighting& prepared, const NormalTransform& normals,
                       const VertexBatch& in, const LitBatch& out, size_t n) {
  const Constants constants = make_constants(prepared, normals, in);
  const bool with_secondary = !out.sr.empty();
  // Colour arrays are read only with colour material, which requires them to be n long; without
  // it they may have any length, so they are not passed on.
  const bool colors = constants.color_material;
  const Group arrays{in.x.data(),
                     in.y.data(),
                     in.z.data(),
                     in.nx.data(),
                     in.ny.data(),
                     in.nz.data(),
                     colors ? in.r.data() : nullptr,
                     colors ? in.g.data() : nullptr,
                     colors ? in.b.data() : nullptr,
                     colors ? in.a.data() : nullptr,
                     in.back_facing.empty() ? nullptr : in.back_facing.data(),
                     out.r.data(),
                     out.g.data(),
                     out.b.data(),
                     out.a.data(),
                     with_secondary ? out.sr.data() : nullptr,
                     with_secondary ? out.sg.data() : nullptr,
                     with_secondary ? out.sb.data() : nullptr};
  size_t first = 0;
  for (; first + kLanes <= n; first += kLanes) light_group(prepared, constants, arrays, first);
  if (first == n) return;
  // The tail: inputs copied into zero-padded buffers, results copied back for the real vertices.
  const size_t count = n - first;
  float input[10][kLanes] = {};
  uint8_t back_facing[kLanes] = {};
  float output[7][kLanes] = {};
  const std::span<const float> inputs[10] = {in.x, in.y, in.z, in.nx, in.ny, in.nz, in.r, in.g, in.b, in.a};
  for (size_t i = 0; i < (colors ? 10 : 6); ++i) {
    std::memcpy(input[i], inputs[i].data() + first, count * sizeof(float));
  }
  if (!in.back_facing.empty()) std::memcpy(back_facing, in.back_facing.data() + first, count);
  light_group(prepared, constants,
              {input[0], input[1], input[2], input[3], input[4], input[5], input[6], input[7], input[8],
               input[9], in.back_facing.empty() ? nullptr : back_facing, output[0], output[1], output[2],
               output[3], with_secondary ? output[4] : nullptr, with_secondary ? output[5] : nullptr,
               with_secondary ? output[6] : nullptr},
              0);
  const std::span<float> outputs[7] = {out.r, out.g, out.b, out.a, out.sr, out.sg, out.sb};
  for (size_t i = 0; i < 7; ++i) {
    if (!outputs[i].empty()) std::memcpy(outputs[i].data() + first, output[i], count * sizeof(float));
  }
}

}  // namespace gazelight::lighting::detail
