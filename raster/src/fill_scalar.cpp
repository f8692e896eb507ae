#include <cstddef>

#include "fill.hpp"
#include "fragment.hpp"

namespace gazelight::raster::detail {

// Fills one set-up triangle, one pixel at a time: the specification of every output bit (fill.hpp
// has the arithmetic). At each covered pixel centre: depth from its plane, clamped, tested and
// written; then the perspective reciprocal of the q plane, the colour and texel coordinates as
// integers, the texture sample and environment, the secondary colour, fog, the alpha test (which moves the
// depth write after it), blending or the logic op, the colour write mask and the store.
void fill_triangle_scalar(const RenderState& state, const TriangleSetup& t, const RenderTarget& target,
                          DrawStats& stats) {
  const ColorView& color = target.color;
  const bool use_depth = state.depth_test && target.depth.values != nullptr;
  const int bytes_per_px = bytes_per_pixel(color.format);

  int64_t row_e0 = t.edges[0].value;
  int64_t row_e1 = t.edges[1].value;
  int64_t row_e2 = t.edges[2].value;
  for (int row = 0; row < t.height; ++row) {
    const int y = t.y + row;
    int64_t e0 = row_e0;
    int64_t e1 = row_e1;
    int64_t e2 = row_e2;
    uint8_t* color_row = color.row(y);
    uint32_t* depth_row = use_depth ? target.depth.row(y) : nullptr;
    for (int column = 0; column < t.width; ++column) {
      if ((e0 | e1 | e2) >= 0) {  // all three biased edge values non-negative
        const int x = t.x + column;
        auto at = [&](Interpolant i) { return plane_at(t.planes[i], t, x, y); };
        bool passes = true;
        uint32_t fragment_depth = 0;
        if (use_depth) {
          fragment_depth = stored_depth(at(kDepth));
          passes = depth_passes(state.depth_func, fragment_depth, depth_row[x]);
          // With the alpha test, depth is written only once the fragment's alpha has passed.
          if (passes && state.depth_write && !state.alpha_test) depth_row[x] = fragment_depth;
        }
        if (passes) {
          const float reciprocal = perspective_reciprocal(at(kQ));
          const float color_reciprocal = reciprocal * kColorReciprocalScale;
          auto channel = [&](Interpolant i) { return color_channel(at(i), color_reciprocal); };
          Rgba8 fragment{channel(kColorR), channel(kColorG), channel(kColorB), channel(kColorA)};
          if (state.texture != nullptr) {
            const float texel_reciprocal = reciprocal * t.tex_scale;
            const int32_t u = texel_coordinate(at(kTexS), texel_reciprocal);
            const int32_t v = texel_coordinate(at(kTexT), texel_reciprocal);
            fragment = apply_tex_env(state.tex_env, fragment,
                                     sample_fixed(*state.texture, state.sampler, u, v), state.tex_env_color);
          }
          if (state.secondary_color) {
            fragment = add_secondary(fragment,
                                     {channel(kSecondaryR), channel(kSecondaryG), channel(kSecondaryB), 0});
          }
          if (state.fog) fragment = apply_fog(fragment, channel(kFog), state.fog_color);
          const bool alpha_passed =
              !state.alpha_test || alpha_passes(state.alpha_func, fragment.a, state.alpha_reference);
          if (alpha_passed && state.alpha_test && use_depth && state.depth_write) {
            depth_row[x] = fragment_depth;
          }
          if (alpha_passed) {
            uint8_t* pixel = color_row + static_cast<ptrdiff_t>(x) * bytes_per_px;
            const bool reads_target = state.blend != BlendMode::kOff || state.color_write_mask != kWriteAll;
            const Rgba8 stored = reads_target ? load_pixel(color.format, pixel) : Rgba8{};
            if (state.logic_op != LogicOp::kCopy) {
              fragment = apply_logic_op(state.logic_op, color.format, fragment, pixel);
            } else if (state.blend == BlendMode::kFactors) {
              fragment = blend_factors(state.blend_source, state.blend_destination, fragment, stored);
            } else if (state.blend != BlendMode::kOff) {
              fragment = blend(state.blend, fragment, stored);
            }
            if (state.color_write_mask != kWriteAll) {
              fragment = apply_color_write_mask(state.color_write_mask, fragment, stored);
            }
            store_pixel(color.format, pixel, fragment);
            ++stats.fragments_written;
          }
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
