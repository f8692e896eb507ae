// The general vector fill: kLanes pixels of a row per step, with the same operations in the same
// order as fill_scalar.cpp, so every bit matches. Coverage, depth and the interpolation run in the
// lanes; texturing and the formats and blends fill_blocks.cpp does not handle go lane by lane
// through the scalar fragment functions. Edges are folded into 32-bit lanes (lane_fragment.hpp);
// triangles too large for that are left to the scalar fill.
#include <algorithm>
#include <cstddef>

#include "fill.hpp"
#include "fragment.hpp"
#include "simd/lane_fragment.hpp"
#include "simd/lanes.hpp"

namespace gazelight::raster::detail {
namespace {

using lanes::depth_to_stored;
using lanes::fold_edge;
using lanes::FoldedEdge;
using lanes::pack;
using lanes::to_unorm8;
using simd::F32;
using simd::I32;
using simd::kLanes;
using simd::U32;

}  // namespace

bool fill_triangle_vector(const RenderState& state, const TriangleSetup& t, const RenderTarget& target,
                          DrawStats& stats) {
  FoldedEdge edges[3];
  for (int i = 0; i < 3; ++i) {
    // The last lane group overshoots the width, and the step after it is taken too.
    if (!fold_edge(t.edges[i], t.width + 2 * kLanes, t.height, edges[i])) return false;
  }
  const ColorView& color = target.color;
  const bool use_depth = state.depth_test && target.depth.values != nullptr;
  const int bytes_per_px = bytes_per_pixel(color.format);
  // Whole-vector colour writes for the common case; anything else goes lane by lane through the
  // same fragment functions as the scalar fill.
  const bool vector_store =
      state.texture == nullptr && state.blend == BlendMode::kOff && color.format != PixelFormat::kRgb565;
  const I32 lanes = simd::lane_index();
  constexpr float kToPixels = 1.0f / static_cast<float>(kSubpixelOne);

  float row_base[kInterpolantCount] = {};  // entries the state does not use stay 0
  for (int row = 0; row < t.height; ++row) {
    const int y = t.y + row;
    const float oy = centre_offset(y, t.anchor_y);
    compute_row_base(state, t, oy, row_base);
    auto evaluate = [&](Interpolant i, F32 ox) { return row_base[i] + t.planes[i].dfdx * ox; };

    I32 k0 = edges[0].row_start + row * edges[0].step_y + lanes * edges[0].step_x;
    I32 k1 = edges[1].row_start + row * edges[1].step_y + lanes * edges[1].step_x;
    I32 k2 = edges[2].row_start + row * edges[2].step_y + lanes * edges[2].step_x;
    uint8_t* color_row = color.row(y);
    uint32_t* depth_row = use_depth ? target.depth.row(y) : nullptr;

    for (int column = 0; column < t.width; column += kLanes) {
      const I32 inside_box = (column + lanes) < t.width;
      I32 mask = ((k0 | k1 | k2) >= 0) & inside_box;
      k0 += edges[0].step_x * kLanes;
      k1 += edges[1].step_x * kLanes;
      k2 += edges[2].step_x * kLanes;
      if (!simd::any(mask)) continue;

      const int x = t.x + column;
      const bool full = column + kLanes <= t.width;
      const I32 x_subpixels = (x + lanes) * kSubpixelOne + (kPixelCentre - t.anchor_x);
      const F32 ox = simd::to_float(x_subpixels) * kToPixels;

      if (use_depth) {
        const U32 fragment_depth = depth_to_stored(evaluate(kDepth, ox));
        U32 stored;
        if (full) {
          stored = simd::load<U32>(depth_row + x);
        } else {
          for (int i = 0; i < kLanes; ++i) stored[i] = inside_box[i] ? depth_row[x + i] : 0u;
        }
        mask &= depth_passes(state.depth_func, fragment_depth, stored);
        if (state.depth_write) {
          const U32 updated = reinterpret_cast<U32>(mask) ? fragment_depth : stored;
          if (full) {
            simd::store(depth_row + x, updated);
          } else {
            for (int i = 0; i < kLanes; ++i) {
              if (inside_box[i]) depth_row[x + i] = updated[i];
            }
          }
        }
        if (!simd::any(mask)) continue;
      }

      const F32 w = 1.0f / evaluate(kQ, ox);
      I32 r = to_unorm8(evaluate(kColorR, ox) * w);
      I32 g = to_unorm8(evaluate(kColorG, ox) * w);
      I32 b = to_unorm8(evaluate(kColorB, ox) * w);
      const I32 a = to_unorm8(evaluate(kColorA, ox) * w);
      I32 sr{}, sg{}, sb{};
      if (state.secondary_color) {
        sr = to_unorm8(evaluate(kSecondaryR, ox) * w);
        sg = to_unorm8(evaluate(kSecondaryG, ox) * w);
        sb = to_unorm8(evaluate(kSecondaryB, ox) * w);
      }
      int written = 0;
      for (int i = 0; i < kLanes; ++i) written += mask[i] != 0;
      stats.fragments_written += static_cast<uint64_t>(written);

      if (vector_store) {
        if (state.secondary_color) {
          r = r + sr < 255 ? r + sr : simd::splat(255);
          g = g + sg < 255 ? g + sg : simd::splat(255);
          b = b + sb < 255 ? b + sb : simd::splat(255);
        }
        const U32 pixels = pack(color.format, r, g, b, a);
        auto* destination = reinterpret_cast<uint32_t*>(color_row + static_cast<ptrdiff_t>(x) * bytes_per_px);
        if (full) {
          const U32 old = simd::load<U32>(destination);
          simd::store(destination, reinterpret_cast<U32>(mask) ? pixels : old);
        } else {
          for (int i = 0; i < kLanes; ++i) {
            if (mask[i]) {
              const uint32_t pixel = pixels[i];
              std::memcpy(destination + i, &pixel, sizeof(uint32_t));
            }
          }
        }
        continue;
      }

      F32 s{}, tc{};
      if (state.texture != nullptr) {
        s = evaluate(kTexS, ox) * w;
        tc = evaluate(kTexT, ox) * w;
      }
      for (int i = 0; i < kLanes; ++i) {
        if (!mask[i]) continue;
        Rgba8 fragment{static_cast<uint8_t>(r[i]), static_cast<uint8_t>(g[i]), static_cast<uint8_t>(b[i]),
                       static_cast<uint8_t>(a[i])};
        if (state.texture != nullptr) {
          fragment =
              apply_tex_env(state.tex_env, fragment, sample(*state.texture, state.sampler, s[i], tc[i]));
        }
        if (state.secondary_color) {
          fragment = add_secondary(fragment, {static_cast<uint8_t>(sr[i]), static_cast<uint8_t>(sg[i]),
                                              static_cast<uint8_t>(sb[i]), 0});
        }
        uint8_t* pixel = color_row + static_cast<ptrdiff_t>(x + i) * bytes_per_px;
        if (state.blend != BlendMode::kOff)
          fragment = blend(state.blend, fragment, load_pixel(color.format, pixel));
        store_pixel(color.format, pixel, fragment);
      }
    }
  }
  return true;
}

}  // namespace gazelight::raster::detail
