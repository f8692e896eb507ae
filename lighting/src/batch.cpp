// light_vertices(): argument checks and dispatch to the float (lanes or scalar) or fixed kernel.
#include <cstring>

#include "gazelight/lighting/batch.hpp"
#include "kernels.hpp"

namespace gazelight::lighting {

bool light_vertices(const PreparedLighting& prepared, Path path, const NormalTransform& normals,
                    const VertexBatch& in, const LitBatch& out) {
  const size_t n = in.x.size();
  const auto sized = [n](auto span) { return span.size() == n; };
  const auto sized_or_empty = [n](auto span) { return span.empty() || span.size() == n; };
  const bool colors_needed = prepared.surface().color_material.enabled;
  const bool ok = sized(in.y) && sized(in.z) && sized(in.nx) && sized(in.ny) && sized(in.nz) &&
                  (colors_needed ? sized(in.r) && sized(in.g) && sized(in.b) && sized(in.a) : true) &&
                  sized_or_empty(in.back_facing) && sized(out.r) && sized(out.g) && sized(out.b) &&
                  sized(out.a) &&
                  ((out.sr.empty() && out.sg.empty() && out.sb.empty()) ||
                   (sized(out.sr) && sized(out.sg) && sized(out.sb)));
  if (!ok) return false;
  if (path == Path::kFloat) {
#if defined(__arm__) && !defined(__aarch64__)
    // ARMv7 NEON flushes denormals (not IEEE), so GCC runs float lanes there on scalar VFP, where
    // the lanes' selects cost more than the reference's branches: the same bits, the faster code.
    detail::light_float(prepared, normals, in, out, n);
#else
    detail::light_float_lanes(prepared, normals, in, out, n);
#endif
    return true;
  }
  if (path == Path::kFloatScalar) {
    detail::light_float(prepared, normals, in, out, n);
    return true;
  }
  const SurfaceState& surface = prepared.surface();
  detail::FixedCall call{};
  call.lights = prepared.fixed_lights().data();
  call.light_count = prepared.fixed_lights().size();
  call.surface = &prepared.fixed_surface();
  call.local_viewer = surface.model.local_viewer;
  call.two_side = surface.model.two_side;
  call.separate_specular = surface.model.color_control == ColorControl::kSeparateSpecular;
  call.color_material = surface.color_material.enabled;
  call.color_faces = static_cast<uint8_t>(surface.color_material.faces);
  call.color_mode = static_cast<uint8_t>(surface.color_material.mode);
  static_assert(sizeof(normals.matrix) == sizeof(call.normal_matrix_bits));
  std::memcpy(call.normal_matrix_bits, &normals.matrix, sizeof(call.normal_matrix_bits));
  call.normalize = normals.normalize;
  call.x = in.x.data();
  call.y = in.y.data();
  call.z = in.z.data();
  call.nx = in.nx.data();
  call.ny = in.ny.data();
  call.nz = in.nz.data();
  call.r = in.r.data();
  call.g = in.g.data();
  call.b = in.b.data();
  call.a = in.a.data();
  call.back_facing = in.back_facing.empty() ? nullptr : in.back_facing.data();
  call.out_r = out.r.data();
  call.out_g = out.g.data();
  call.out_b = out.b.data();
  call.out_a = out.a.data();
  call.out_sr = out.sr.empty() ? nullptr : out.sr.data();
  call.out_sg = out.sg.empty() ? nullptr : out.sg.data();
  call.out_sb = out.sb.empty() ? nullptr : out.sb.data();
  call.n = n;
  detail::light_fixed(call);
  return true;
}

}  // namespace gazelight::lighting
