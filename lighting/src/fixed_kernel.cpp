// The fixed-point lighting kernel: the float kernel's equations in integer arithmetic only (formats
// in fixed_format.hpp). Built with -mgeneral-regs-only where available, so any FPU use is an error.
#include <cstdint>

#include "fixed_math.hpp"
#include "gazelight/lighting/fixed_format.hpp"
#include "kernels.hpp"

namespace gazelight::lighting::detail {
namespace {

using fixed::kOneQ24;
using fixed::kOneQ30;

constexpr int64_t kSumLimit = INT32_MAX;                 // sums saturate at ±128 (Q.24)
constexpr int64_t kEyeNormalLimit = 2 * fixed::kOneQ30;  // eye normal components clamped to ±2

struct Face {
  int32_t ambient[3], diffuse[3], specular[3], emission[3];
  int32_t alpha;
  int64_t shininess;
};

void copy3(const int32_t* from, int32_t* to) {
  to[0] = from[0];
  to[1] = from[1];
  to[2] = from[2];
}

Face fixed_face_terms(const FixedCall& call, bool back, const int32_t color[4]) {
  const FixedFace& source = back ? call.surface->back : call.surface->front;
  Face face;
  copy3(source.ambient, face.ambient);
  copy3(source.diffuse, face.diffuse);
  copy3(source.specular, face.specular);
  copy3(source.emission, face.emission);
  face.alpha = source.diffuse[3];
  face.shininess = source.shininess;
  const auto faces = static_cast<Faces>(call.color_faces);
  const bool tracked =
      faces == Faces::kFrontAndBack || (back ? faces == Faces::kBack : faces == Faces::kFront);
  if (call.color_material && tracked) {
    switch (static_cast<ColorMaterialMode>(call.color_mode)) {
      case ColorMaterialMode::kAmbient:
        copy3(color, face.ambient);
        break;
      case ColorMaterialMode::kDiffuse:
        copy3(color, face.diffuse);
        face.alpha = color[3];
        break;
      case ColorMaterialMode::kSpecular:
        copy3(color, face.specular);
        break;
      case ColorMaterialMode::kEmission:
        copy3(color, face.emission);
        break;
      case ColorMaterialMode::kAmbientAndDiffuse:
        copy3(color, face.ambient);
        copy3(color, face.diffuse);
        face.alpha = color[3];
        break;
    }
  }
  return face;
}

int32_t q24_from(const float* p) {
  return static_cast<int32_t>(fixed::saturate(fixed::from_float_bits(fixed::load_bits(p), 24), INT32_MAX));
}

// The normal matrix with a shared exponent: entries · 2^matrix_frac, the largest below 2^28.
struct FixedMatrix {
  int64_t m[9];  // column-major
  int frac;
};

FixedMatrix fixed_normal_matrix(const uint32_t bits[9]) {
  int largest_exponent = -127;
  for (int i = 0; i < 9; ++i) {
    const int e = fixed::float_exponent(bits[i]);
    if (e > largest_exponent) largest_exponent = e;
  }
  FixedMatrix out;
  out.frac = 27 - largest_exponent;  // |entry| < 2^(e + 1) → < 2^28
  if (out.frac > 60) out.frac = 60;
  for (int i = 0; i < 9; ++i) out.m[i] = fixed::from_float_bits(bits[i], out.frac);
  return out;
}

// An eye-space normal in Q.30 from an object-space normal (float bits).
void transform_normal(const FixedMatrix& matrix, bool normalize, const float* nx, const float* ny,
                      const float* nz, int64_t out[3]) {
  constexpr int kNormalFrac = 28;  // object normals in Q.28 (|n| < 8)
  constexpr int64_t kObjectLimit = (int64_t{8} << kNormalFrac) - 1;
  const int64_t n[3] = {
      fixed::saturate(fixed::from_float_bits(fixed::load_bits(nx), kNormalFrac), kObjectLimit),
      fixed::saturate(fixed::from_float_bits(fixed::load_bits(ny), kNormalFrac), kObjectLimit),
      fixed::saturate(fixed::from_float_bits(fixed::load_bits(nz), kNormalFrac), kObjectLimit)};
  int64_t e[3];
  for (int row = 0; row < 3; ++row) {
    e[row] = matrix.m[row] * n[0] + matrix.m[3 + row] * n[1] + matrix.m[6 + row] * n[2];
  }
  if (normalize) {
    const fixed::Normalized unit = fixed::normalize(e[0], e[1], e[2]);
    for (int i = 0; i < 3; ++i) out[i] = unit.v[i];
    return;
  }
  const int shift = matrix.frac + kNormalFrac - 30;  // products are in Q.(frac + 28)
  for (int i = 0; i < 3; ++i) {
    const int64_t value = shift >= 0 ? e[i] >> shift : fixed::saturate(e[i], INT64_MAX >> -shift) << -shift;
    out[i] = fixed::saturate(value, kEyeNormalLimit);
  }
}

int64_t mul_q24(int64_t a, int64_t b) {
  return (a * b) >> 24;
}

// 1/denominator for a Q.32 denominator, in Q.24, saturating at kMaxAttenuation.
int64_t reciprocal_q24(int64_t denominator) {
  constexpr int64_t kMaxAttenuationQ24 = int64_t{64} << 24;
  if (denominator <= 0) return kMaxAttenuationQ24;
  const fixed::Rsqrt r = fixed::rsqrt(static_cast<uint64_t>(denominator));
  // 1/denominator = 2^56 · y² · 2^(2·half_shift − 122) in Q.24.
  const int shift = 66 - 2 * r.half_shift;
  const int64_t value = (r.y * r.y) >> shift;
  return value > kMaxAttenuationQ24 ? kMaxAttenuationQ24 : value;
}

}  // namespace

void light_fixed(const FixedCall& call) {
  const FixedMatrix matrix = fixed_normal_matrix(call.normal_matrix_bits);
  const int32_t* model_ambient = call.surface->model_ambient;
  for (size_t i = 0; i < call.n; ++i) {
    constexpr int64_t kPositionLimit = INT32_MAX;
    const int64_t vertex[3] = {
        fixed::saturate(fixed::from_float_bits(fixed::load_bits(call.x + i), 20), kPositionLimit),
        fixed::saturate(fixed::from_float_bits(fixed::load_bits(call.y + i), 20), kPositionLimit),
        fixed::saturate(fixed::from_float_bits(fixed::load_bits(call.z + i), 20), kPositionLimit)};
    int64_t normal[3];
    transform_normal(matrix, call.normalize, call.nx + i, call.ny + i, call.nz + i, normal);
    const bool back = call.two_side && call.back_facing != nullptr && call.back_facing[i] != 0;
    if (back) {
      for (int64_t& c : normal) c = -c;
    }
    int32_t color[4] = {static_cast<int32_t>(kOneQ24), static_cast<int32_t>(kOneQ24),
                        static_cast<int32_t>(kOneQ24), static_cast<int32_t>(kOneQ24)};
    if (call.color_material) {
      color[0] = q24_from(call.r + i);
      color[1] = q24_from(call.g + i);
      color[2] = q24_from(call.b + i);
      color[3] = q24_from(call.a + i);
    }
    const Face face = fixed_face_terms(call, back, color);
    int32_t to_eye[3] = {0, 0, static_cast<int32_t>(kOneQ30)};
    if (call.local_viewer) {
      const fixed::Normalized eye = fixed::normalize(-vertex[0], -vertex[1], -vertex[2]);
      copy3(eye.v, to_eye);
    }

    int64_t ambient_sum[3] = {0, 0, 0}, diffuse_sum[3] = {0, 0, 0}, specular_sum[3] = {0, 0, 0};
    for (size_t l = 0; l < call.light_count; ++l) {
      const FixedLight& light = call.lights[l];
      int32_t to_light[3];
      int64_t scale = kOneQ24;  // att · spot
      if (light.positional) {
        const fixed::Normalized offset = fixed::normalize(
            light.position[0] - vertex[0], light.position[1] - vertex[1], light.position[2] - vertex[2]);
        copy3(offset.v, to_light);
        if (light.attenuated) {
          // The distance is length_mantissa · 2^length_shift in Q.20 units; in Q.30:
          const int distance_shift = offset.length_shift + 30 - fixed::kPositionFracBits;
          const int64_t distance = distance_shift >= 0 ? offset.length_mantissa << distance_shift
                                                       : offset.length_mantissa >> -distance_shift;
          const uint64_t d = static_cast<uint64_t>(distance);
          const uint64_t distance_squared = static_cast<uint64_t>(fixed::mul_shift(d, d, 30));  // Q.30
          // k0 + k1·d + k2·d² in Q.32 (k1, k2 in Q.48), each term saturating at 2^62.
          const int64_t linear = fixed::mul_shift(static_cast<uint64_t>(light.k1), d, 46);
          const int64_t quadratic = fixed::mul_shift(static_cast<uint64_t>(light.k2), distance_squared, 46);
          constexpr int64_t kTermLimit = int64_t{1} << 62;
          const int64_t denominator =
              fixed::saturate(fixed::saturate(light.k0 + linear, kTermLimit) + quadratic, kTermLimit);
          scale = reciprocal_q24(denominator);
        }
      } else {
        copy3(light.direction, to_light);
      }
      if (light.spot) {
        int64_t cos_angle = -fixed::dot_q30(to_light, light.spot_direction);
        if (cos_angle > kOneQ30) cos_angle = kOneQ30;  // both are unit vectors
        if (cos_angle > light.cos_cutoff) {
          scale = (scale * fixed::power_q30(cos_angle, light.spot_exponent)) >> 30;
        } else {
          scale = 0;
        }
      }
      for (int c = 0; c < 3; ++c) ambient_sum[c] += mul_q24(scale, light.ambient[c]);
      const int64_t n_dot_l = fixed::dot_q30(normal, to_light);
      if (n_dot_l <= 0) continue;
      const int64_t diffuse_scale = (scale * n_dot_l) >> 30;  // Q.24
      for (int c = 0; c < 3; ++c) diffuse_sum[c] += mul_q24(diffuse_scale, light.diffuse[c]);
      int32_t half[3];
      if (call.local_viewer || light.positional) {
        const fixed::Normalized h =
            fixed::normalize(int64_t{to_light[0]} + to_eye[0], int64_t{to_light[1]} + to_eye[1],
                             int64_t{to_light[2]} + to_eye[2]);
        copy3(h.v, half);
      } else {
        copy3(light.infinite_half, half);
      }
      const int64_t power = fixed::power_q30(fixed::dot_q30(normal, half), face.shininess);  // ≤ 16 in Q.30
      const int64_t specular_scale = (scale * (power >> 4)) >> 26;                           // Q.24
      for (int c = 0; c < 3; ++c) specular_sum[c] += mul_q24(specular_scale, light.specular[c]);
    }

    int64_t primary[3], secondary[3];
    for (int c = 0; c < 3; ++c) {
      const int64_t ambient = fixed::saturate(model_ambient[c] + ambient_sum[c], kSumLimit);
      const int64_t specular = mul_q24(face.specular[c], fixed::saturate(specular_sum[c], kSumLimit));
      primary[c] = face.emission[c] + mul_q24(face.ambient[c], ambient) +
                   mul_q24(face.diffuse[c], fixed::saturate(diffuse_sum[c], kSumLimit));
      if (call.separate_specular) {
        secondary[c] = specular;
      } else {
        primary[c] += specular;
        secondary[c] = 0;
      }
    }
    const auto store = [](float* dst, int64_t value_q24) {
      const uint32_t bits = fixed::float_bits_from_q24(value_q24);
      std::memcpy(dst, &bits, sizeof bits);
    };
    store(call.out_r + i, primary[0]);
    store(call.out_g + i, primary[1]);
    store(call.out_b + i, primary[2]);
    store(call.out_a + i, face.alpha);
    if (call.out_sr != nullptr) {
      store(call.out_sr + i, secondary[0]);
      store(call.out_sg + i, secondary[1]);
      store(call.out_sb + i, secondary[2]);
    }
  }
}

}  // namespace gazelight::lighting::detail
