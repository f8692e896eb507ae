#include <cstddef>

#include "fill.hpp"
#include "fragment.hpp"

namespace gazelight::raster::detail {

// Fills one set-up triangle. At each covered pixel centre every interpolant is its plane evaluated
// as (f0 + dfdy·oy) + dfdx·ox (Plane); depth is used as is, every other attribute is
// perspective-corrected by one division: value = plane(a·q) · (1 / plane(q)). The operation order
// is fixed: faster paths reproduce it exactly.
void fill_triangle_scalar(const RenderState& state, const TriangleSetup& t, const RenderTarget& target,
                          DrawStats& stats) {
  const ColorView& color = target.color;
  const bool use_depth = state.depth_test && target.depth.values != nullptr;
  const int bytes_per_px = bytes_per_pixel(color.format);

  int64_t row_e0 = t.edges[0].value;
  int64_t row_e1 = t.edges[1].value;
  int64_t row_e2 = t.edges[2].value;
  float row_base[kInterpolantCount] = {};  // entries the state does not use stay 0
  for (int row = 0; row < t.height; ++row) {
    const int y = t.y + row;
    const float oy = centre_offset(y, t.anchor_y);
    compute_row_base(state, t, oy, row_base);
    auto evaluate = [&](Interpolant i, float ox) { return row_base[i] + t.planes[i].dfdx * ox; };

    int64_t e0 = row_e0;
    int64_t e1 = row_e1;
    int64_t e2 = row_e2;
    uint8_t* color_row = color.row(y);
    uint32_t* depth_row = use_depth ? target.depth.row(y) : nullptr;
    for (int column = 0; column < t.width; ++column) {
      if ((e0 | e1 | e2) >= 0) {  // all three biased edge values non-negative
        const int x = t.x + column;
        const float ox = centre_offset(x, t.anchor_x);
        bool passes = true;
        if (use_depth) {
          const float z = evaluate(kDepth, ox);
          const uint32_t fragment_depth = depth_to_stored(z);
          passes = depth_passes(state.depth_func, fragment_depth, depth_row[x]);
          if (passes && state.depth_write) depth_row[x] = fragment_depth;
        }
        if (passes) {
          const float w = 1.0f / evaluate(kQ, ox);
          Rgba8 fragment{to_unorm8(evaluate(kColorR, ox) * w), to_unorm8(evaluate(kColorG, ox) * w),
                         to_unorm8(evaluate(kColorB, ox) * w), to_unorm8(evaluate(kColorA, ox) * w)};
          if (state.texture != nullptr) {
            const float s = evaluate(kTexS, ox) * w;
            const float tc = evaluate(kTexT, ox) * w;
            fragment = apply_tex_env(state.tex_env, fragment, sample(*state.texture, state.sampler, s, tc));
          }
          if (state.secondary_color) {
            fragment = add_secondary(
                fragment, {to_unorm8(evaluate(kSecondaryR, ox) * w), to_unorm8(evaluate(kSecondaryG, ox) * w),
                           to_unorm8(evaluate(kSecondaryB, ox) * w), 0});
          }
          uint8_t* pixel = color_row + static_cast<ptrdiff_t>(x) * bytes_per_px;
          if (state.blend != BlendMode::kOff) {
            fragment = blend(state.blend, fragment, load_pixel(color.format, pixel));
          }
          store_pixel(color.format, pixel, fragment);
          ++stats.fragments_written;
        }
      }
      e0 += t.edges[0].step_x;
      e1 += t.edges[1].step_x;
      e2 += t.edges[2].step_x;
    }
    row_e0 += t.edges[0].step_y;
    row_e1 += t.edges[1].step_y;
    row_e2 += t.edges[2].step_y;
  }
}

}  // namespace gazelight::raster::detail
