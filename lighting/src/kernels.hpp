// The lighting kernels behind light_vertices(). Arrays are already checked to be n long.
#pragma once

#include <cstddef>
#include <cstdint>

#include "gazelight/lighting/batch.hpp"

namespace gazelight::lighting::detail {

/// Whether colour material set to `faces` replaces terms of the back (or front) material.
inline bool color_material_tracks(Faces faces, bool back) {
  return faces == Faces::kFrontAndBack || (back ? faces == Faces::kBack : faces == Faces::kFront);
}

/// Puts the vertex colour into the material terms that colour material tracks for this face, for
/// the scalar kernel's glm::vec3 terms and the lanes' alike (`Terms` has ambient, diffuse, specular,
/// emission and alpha).
template <typename Terms, typename Color, typename Alpha>
void apply_color_material(const ColorMaterial& cm, bool back, const Color& color, Alpha alpha, Terms& terms) {
  if (!cm.enabled || !color_material_tracks(cm.faces, back)) return;
  const bool ambient =
      cm.mode == ColorMaterialMode::kAmbient || cm.mode == ColorMaterialMode::kAmbientAndDiffuse;
  const bool diffuse =
      cm.mode == ColorMaterialMode::kDiffuse || cm.mode == ColorMaterialMode::kAmbientAndDiffuse;
  if (ambient) terms.ambient = color;
  if (diffuse) {
    terms.diffuse = color;
    terms.alpha = alpha;
  }
  if (cm.mode == ColorMaterialMode::kSpecular) terms.specular = color;
  if (cm.mode == ColorMaterialMode::kEmission) terms.emission = color;
}

/// The float reference, one vertex at a time (float_kernel.cpp).
void light_float(const PreparedLighting& prepared, const NormalTransform& normals, const VertexBatch& in,
                 const LitBatch& out, size_t n);
/// The same bits, kLanes vertices at a time (float_lanes_kernel.cpp).
void light_float_lanes(const PreparedLighting& prepared, const NormalTransform& normals,
                       const VertexBatch& in, const LitBatch& out, size_t n);

/// Everything the fixed kernel reads, with no float-typed value in it (the kernel's translation unit
/// is compiled without FPU registers).
struct FixedCall {
  const FixedLight* lights;
  size_t light_count;
  const FixedSurface* surface;
  bool local_viewer, two_side, separate_specular;
  bool color_material;
  uint8_t color_faces;  // Faces
  uint8_t color_mode;   // ColorMaterialMode
  /// The NormalTransform's matrix (column-major) as float bits, and its normalize flag.
  uint32_t normal_matrix_bits[9];
  bool normalize;
  const float *x, *y, *z, *nx, *ny, *nz, *r, *g, *b, *a;
  const uint8_t* back_facing;                                       // may be null
  float *out_r, *out_g, *out_b, *out_a, *out_sr, *out_sg, *out_sb;  // secondary may be null
  size_t n;
};

void light_fixed(const FixedCall& call);

}  // namespace gazelight::lighting::detail
