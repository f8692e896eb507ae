// The block fill's kernel (private to raster/): one triangle, every stage in the lanes (coverage,
// depth test, perspective-correct Gouraud, texture sampling and environment, secondary colour,
// blending, format conversion), with the arithmetic of fill.hpp, so every bit matches
// fill_scalar.cpp. Planes are modular integer sums, so a block's values are the band's start values
// stepped by whole blocks, exactly. fill_blocks.cpp instantiates it for untextured triangles,
// fill_blocks_textured.cpp for textured ones (two files, so the two halves compile in parallel).
//
// A block is 4 pixels of a row (4 lanes) or 4 × 2 pixels (8 lanes, AVX2), so both lane widths walk
// 4-pixel columns, one band of block rows at a time. Each band visits only the blocks between the
// bounds its three edges allow (the covered pixels of a row are contiguous), so lanes stay busy on
// small triangles and no block outside a large one is touched; inside those bounds every block is
// shaded under its coverage mask, with no "any pixel covered?" branch for untextured triangles
// (those mispredict more than they save; sampling a texture costs more than the mispredict). Blocks
// the depth test hides entirely skip their colour work. Blocks inside the writable rectangle are
// read and written as whole vectors (lanes outside the triangle write back what they read); blocks
// reaching past it go lane by lane.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>

#include "fill.hpp"
#include "fragment.hpp"
#include "gazelight/core/simd.hpp"
#include "gazelight/raster/fill_kernels.hpp"
#include "lanes/fragment.hpp"
#include "lanes/texture.hpp"

namespace gazelight::raster::detail::blocks {

using lanes::FoldedEdge;
using lanes::LaneTexture;
using simd::F32;
using simd::I32;
using simd::kLanes;
using simd::U16;
using simd::U32;

inline constexpr int kBlockWidth = 4;
inline constexpr int kBlockHeight = kLanes / kBlockWidth;
static_assert(kBlockWidth * kBlockHeight == kLanes);

/// The depth test, with the two common functions compiled in (gazelight/raster/fill_kernels.hpp).
using DepthTest = KernelDepth;
/// Whether and how the kernel samples the state's texture. kBilinearRepeat: bilinear from a texture
/// for which lanes::repeats_power_of_two() holds.
using Texturing = KernelTexturing;

/// What every kernel instantiation takes: the triangle, its folded edges and where it draws.
struct BlockJob {
  const RenderState& state;
  const TriangleSetup& t;
  const ClipRect& rect;
  const RenderTarget& target;
  const FoldedEdge (&edges)[3];
  /// The state's texture as the lanes read it (unused without texturing).
  const LaneTexture& texture;
  DrawStats& stats;
};

/// A kernel: fill_with() for one key.
using KernelFunction = void (*)(const BlockJob&);

/// The slot of a key in a table indexed by every choice (some slots hold no kernel).
constexpr int kernel_slot(const FillKernelKey& k) {
  return (((static_cast<int>(k.texturing) * 4 + static_cast<int>(k.depth)) * 3 + static_cast<int>(k.format)) *
              3 +
          static_cast<int>(k.blend)) *
             2 +
         (k.secondary_color ? 1 : 0);
}
inline constexpr int kKernelSlots = 4 * 4 * 3 * 3 * 2;

/// A kernel and its key.
struct KernelEntry {
  FillKernelKey key;
  KernelFunction fill;
};

/// The kernels compiled in fill_blocks.cpp (untextured) and fill_blocks_textured.cpp (textured).
std::span<const KernelEntry> untextured_kernels();
std::span<const KernelEntry> textured_kernels();
/// The textured kernel of `key` (fill_blocks_textured.cpp), or nullptr.
KernelFunction find_textured_kernel(const FillKernelKey& key);

namespace kernel {

// Column and row of each lane inside its block.
#if defined(__AVX2__)
constexpr I32 kLaneColumn = {0, 1, 2, 3, 0, 1, 2, 3};
constexpr I32 kLaneRow = {0, 0, 0, 0, 1, 1, 1, 1};
#else
constexpr I32 kLaneColumn = {0, 1, 2, 3};
constexpr I32 kLaneRow = {0, 0, 0, 0};
#endif

// Memory of one band: the rows of colour and depth its blocks touch, as bytes (a colour stride need
// not be a multiple of the pixel size, so every access is a memcpy).
struct BandMemory {
  uint8_t* color[kBlockHeight];
  uint8_t* depth[kBlockHeight];
};

// Whole blocks of kBytes-sized pixels (4: a 32-bit pixel per lane; 2: RGB565, a 16-bit pixel in
// each lane's low half).
template <int kBytes>
U32 load_block(uint8_t* const (&rows)[kBlockHeight], int x) {
  constexpr size_t kRowBytes = size_t{kBlockWidth} * kBytes;
  if constexpr (kBytes == 4) {
    U32 v;
    for (int r = 0; r < kBlockHeight; ++r) {
      std::memcpy(reinterpret_cast<uint8_t*>(&v) + r * kRowBytes,
                  rows[r] + static_cast<ptrdiff_t>(x) * kBytes, kRowBytes);
    }
    return v;
  } else {
    U16 v;
    for (int r = 0; r < kBlockHeight; ++r) {
      std::memcpy(reinterpret_cast<uint8_t*>(&v) + r * kRowBytes,
                  rows[r] + static_cast<ptrdiff_t>(x) * kBytes, kRowBytes);
    }
    return __builtin_convertvector(v, U32);
  }
}
template <int kBytes>
void store_block(uint8_t* const (&rows)[kBlockHeight], int x, U32 v) {
  constexpr size_t kRowBytes = size_t{kBlockWidth} * kBytes;
  if constexpr (kBytes == 4) {
    for (int r = 0; r < kBlockHeight; ++r) {
      std::memcpy(rows[r] + static_cast<ptrdiff_t>(x) * kBytes,
                  reinterpret_cast<const uint8_t*>(&v) + r * kRowBytes, kRowBytes);
    }
  } else {
    const U16 narrow = __builtin_convertvector(v, U16);
    for (int r = 0; r < kBlockHeight; ++r) {
      std::memcpy(rows[r] + static_cast<ptrdiff_t>(x) * kBytes,
                  reinterpret_cast<const uint8_t*>(&narrow) + r * kRowBytes, kRowBytes);
    }
  }
}
// Lane by lane, for blocks reaching past the writable rectangle: only lanes set in `selected` are
// read or written.
template <int kBytes>
U32 load_lanes(uint8_t* const (&rows)[kBlockHeight], int x, I32 selected) {
  U32 v{};
  for (int i = 0; i < kLanes; ++i) {
    if (selected[i] != 0) {
      uint32_t value = 0;  // little-endian: a 2-byte pixel lands in the low half
      std::memcpy(&value, rows[i / kBlockWidth] + static_cast<ptrdiff_t>(x + i % kBlockWidth) * kBytes,
                  kBytes);
      v[i] = value;
    }
  }
  return v;
}
template <int kBytes>
void store_lanes(uint8_t* const (&rows)[kBlockHeight], int x, I32 selected, U32 v) {
  for (int i = 0; i < kLanes; ++i) {
    if (selected[i] != 0) {
      const uint32_t value = v[i];
      std::memcpy(rows[i / kBlockWidth] + static_cast<ptrdiff_t>(x + i % kBlockWidth) * kBytes, &value,
                  kBytes);
    }
  }
}

}  // namespace kernel

template <PixelFormat kFormat, BlendMode kBlend, bool kSecondary, DepthTest kDepthTest, Texturing kTexturing>
void fill_with(const BlockJob& job) {
  using namespace kernel;
  constexpr int kBytes = bytes_per_pixel(kFormat);
  constexpr bool kTextured = kTexturing != Texturing::kNone;
  // Alpha reaches memory only in RGBA8888, and the colour only through alpha blending otherwise.
  constexpr bool kNeedsAlpha = kFormat == PixelFormat::kRgba8888 || kBlend == BlendMode::kAlpha;
  const TriangleSetup& t = job.t;
  // Everything the loops read is copied into locals first: the colour and depth stores are byte
  // copies that could alias any memory reachable from outside, which would force reloads.
  constexpr bool kUsesDepth = kDepthTest != DepthTest::kOff;
  constexpr auto kUsed = [](int i) {
    if (i == kDepth) return kUsesDepth;
    if (i == kColorA) return kNeedsAlpha;
    if (i >= kSecondaryR && i <= kSecondaryB) return kSecondary;
    if (i == kTexS || i == kTexT) return kTextured;
    if (i == kFog) return false;  // fogged draws fill with the scalar path
    return true;                  // q and the colour
  };
  // Per used plane: the lanes' offsets inside a block, and the step from one block to the next.
  U32 plane_lane_offset[kInterpolantCount] = {};
  U32 block_step[kInterpolantCount] = {};
  for (int i = 0; i < kInterpolantCount; ++i) {
    if (!kUsed(i)) continue;
    const IntPlane& p = t.planes[i];
    plane_lane_offset[i] = reinterpret_cast<U32>(kLaneColumn) * p.dx + reinterpret_cast<U32>(kLaneRow) * p.dy;
    block_step[i] = simd::splat(p.dx * uint32_t{kBlockWidth});
  }
  const DepthFunc depth_func = job.state.depth_func;
  const bool depth_write = job.state.depth_write;
  const TexEnv tex_env = job.state.tex_env;
  const LaneTexture texture = job.texture;
  const F32 tex_scale = simd::splat(t.tex_scale);
  const bool depth_inside = t.depth_inside;
  const int box_x = t.x;
  const int box_y = t.y;
  const int width = t.width;
  const int height = t.height;
  const int rect_x1 = job.rect.x1;
  const int rect_y1 = job.rect.y1;
  const FoldedEdge e0 = job.edges[0];
  const FoldedEdge e1 = job.edges[1];
  const FoldedEdge e2 = job.edges[2];
  const I32 lane_offset0 = kLaneRow * e0.step_y + kLaneColumn * e0.step_x;
  const I32 lane_offset1 = kLaneRow * e1.step_y + kLaneColumn * e1.step_x;
  const I32 lane_offset2 = kLaneRow * e2.step_y + kLaneColumn * e2.step_x;
  const ColorView color = job.target.color;
  const DepthView depth = job.target.depth;
  I32 written{};

  // The folded edge values of the block at (column, row) of the box; every term fits (fold_edge()).
  auto edge_at = [](const FoldedEdge& e, I32 lane_offset, int row, int column) {
    const auto start =
        static_cast<int32_t>(int64_t{e.row_start} + int64_t{row} * e.step_y + int64_t{column} * e.step_x);
    return start + lane_offset;
  };

  // The planes' values at the lanes of the block at box column `column` of band `row`.
  using Values = U32[kInterpolantCount];
  auto values_at = [&](int row, int column, Values& out) __attribute__((always_inline)) {
    const auto dx = static_cast<uint32_t>(box_x + column - t.origin_x);
    const auto dy = static_cast<uint32_t>(box_y + row - t.origin_y);
    for (int i = 0; i < kInterpolantCount; ++i) {
      if (!kUsed(i)) continue;
      const IntPlane& p = t.planes[i];
      out[i] = simd::splat(p.v0 + p.dx * dx + p.dy * dy) + plane_lane_offset[i];
    }
  };

  struct Band {
    BandMemory memory;
    I32 rows_inside;
    // The band's rows all lie inside the writable rectangle; rows past it are never touched.
    bool rows_writable;
  };
  auto begin_band = [&](int row) __attribute__((always_inline)) {
    Band band;
    const int y = box_y + row;
    band.rows_inside = (row + kLaneRow) < height;
    band.rows_writable = y + kBlockHeight <= rect_y1;
    for (int r = 0; r < kBlockHeight; ++r) {
      const int clamped_y = std::min(y + r, rect_y1 - 1);
      band.memory.color[r] = color.row(clamped_y);
      band.memory.depth[r] =
          depth.values != nullptr ? reinterpret_cast<uint8_t*>(depth.row(clamped_y)) : nullptr;
    }
    return band;
  };

  // Shades the block at box column `column` of the band: `mask` marks the lanes whose centres pass
  // the edge test, `values` holds the planes at its lanes. Lanes outside the bounding box fail the
  // edge test unless the box was cut by the writable rectangle; only blocks reaching past that
  // rectangle need the box test.
  auto shade = [&](const Band& band, int column, const Values& values, I32 mask)
      __attribute__((always_inline)) {
    const int x = box_x + column;
    const bool whole = band.rows_writable && x + kBlockWidth <= rect_x1;
    if (!whole) mask &= band.rows_inside & ((column + kLaneColumn) < width);
    const BandMemory& memory = band.memory;
    auto plane = [&](Interpolant i) { return reinterpret_cast<I32>(values[i]); };
    if constexpr (kUsesDepth) {
      const U32 fragment_depth =
          depth_inside ? reinterpret_cast<U32>(plane(kDepth)) : lanes::stored_depth(plane(kDepth));
      const U32 stored = whole ? load_block<4>(memory.depth, x) : load_lanes<4>(memory.depth, x, mask);
      if constexpr (kDepthTest == DepthTest::kLess) {
        mask &= fragment_depth < stored;
      } else if constexpr (kDepthTest == DepthTest::kLequal) {
        mask &= fragment_depth <= stored;
      } else {
        mask &= depth_passes(depth_func, fragment_depth, stored);
      }
      if (depth_write) {
        const U32 updated = reinterpret_cast<U32>(mask) ? fragment_depth : stored;
        if (whole) {
          store_block<4>(memory.depth, x, updated);
        } else {
          store_lanes<4>(memory.depth, x, mask, updated);
        }
      }
      // Hidden blocks come in runs (behind a nearer surface), so this branch predicts well.
      if constexpr (!kTextured) {
        if (!simd::any(mask)) return;
      }
    }
    if constexpr (kTextured) {
      if (!simd::any(mask)) return;
    }
    const F32 reciprocal = lanes::perspective_reciprocal(plane(kQ));
    const F32 color_reciprocal = reciprocal * simd::constant(kColorReciprocalScale);
    auto primary = [&](Interpolant i) { return lanes::color_channel(plane(i), color_reciprocal); };
    I32 r{}, g{}, b{}, a{};
    // Stores the block's packed pixels: whole blocks as a vector under the mask, others lane by lane.
    auto store = [&](U32 pixels, U32 old) __attribute__((always_inline)) {
      if (whole) {
        store_block<kBytes>(memory.color, x, reinterpret_cast<U32>(mask) ? pixels : old);
      } else {
        store_lanes<kBytes>(memory.color, x, mask, pixels);
      }
      written -= mask;  // a set lane is −1
    };
    if constexpr (kTextured) {
      const F32 texel_reciprocal = reciprocal * tex_scale;
      const I32 u = lanes::texel_coordinate(plane(kTexS), texel_reciprocal);
      const I32 v = lanes::texel_coordinate(plane(kTexT), texel_reciprocal);
      lanes::Channels texel;
      if constexpr (kTexturing == Texturing::kNearest) {
        texel = lanes::sample_nearest(texture, u, v);
      } else {
        const lanes::Pixels16 filtered =
            lanes::sample_bilinear<kTexturing == Texturing::kBilinearRepeat>(texture, u, v);
        // 32-bit pixels without blending or a secondary colour stay interleaved to the store, for
        // REPLACE and MODULATE (the modes textured scenes use).
        constexpr bool kPackedStore = kBytes == 4 && kBlend == BlendMode::kOff && !kSecondary;
        if constexpr (kPackedStore) {
          if (tex_env != TexEnv::kDecal) {
            lanes::Pixels16 result = filtered;
            if (tex_env == TexEnv::kModulate) {
              const I32 alpha = kNeedsAlpha ? primary(kColorA) : I32{};
              result = lanes::multiply_unorm8(
                  lanes::interleave(primary(kColorR), primary(kColorG), primary(kColorB), alpha), filtered);
            }
            U32 pixels;
            if constexpr (kFormat == PixelFormat::kXrgb8888) {
              pixels = lanes::rgba_to_xrgb(lanes::narrow(result));
            } else {
              pixels = lanes::narrow(result);
            }
            store(pixels, whole ? load_block<kBytes>(memory.color, x) : U32{});
            return;
          }
        }
        texel = lanes::deinterleave(filtered);
      }
      // apply_tex_env(); the primary colour's channels a mode ignores are not computed.
      switch (tex_env) {
        case TexEnv::kReplace:
          r = texel.r;
          g = texel.g;
          b = texel.b;
          a = texel.a;
          break;
        case TexEnv::kModulate:
          r = lanes::multiply_unorm8(primary(kColorR), texel.r);
          g = lanes::multiply_unorm8(primary(kColorG), texel.g);
          b = lanes::multiply_unorm8(primary(kColorB), texel.b);
          if constexpr (kNeedsAlpha) a = lanes::multiply_unorm8(primary(kColorA), texel.a);
          break;
        case TexEnv::kDecal: {
          const I32 keep = 255 - texel.a;
          r = lanes::divide_by_255(simd::multiply_add_small(primary(kColorR), keep, texel.r, texel.a));
          g = lanes::divide_by_255(simd::multiply_add_small(primary(kColorG), keep, texel.g, texel.a));
          b = lanes::divide_by_255(simd::multiply_add_small(primary(kColorB), keep, texel.b, texel.a));
          if constexpr (kNeedsAlpha) a = primary(kColorA);
          break;
        }
        case TexEnv::kAdd:
        case TexEnv::kBlend:
          break;  // filled by the scalar path (block_fill_covers())
      }
    } else {
      r = primary(kColorR);
      g = primary(kColorG);
      b = primary(kColorB);
      if constexpr (kNeedsAlpha) a = primary(kColorA);
    }
    if constexpr (kSecondary) {
      r = lanes::add_saturate(r, primary(kSecondaryR));
      g = lanes::add_saturate(g, primary(kSecondaryG));
      b = lanes::add_saturate(b, primary(kSecondaryB));
    }
    const U32 old = whole ? load_block<kBytes>(memory.color, x) : load_lanes<kBytes>(memory.color, x, mask);
    if constexpr (kBlend == BlendMode::kAlpha) {
      const lanes::Channels d = lanes::unpack(kFormat, old);
      const I32 keep = 255 - a;
      r = lanes::divide_by_255(simd::multiply_add_small(r, a, d.r, keep));
      g = lanes::divide_by_255(simd::multiply_add_small(g, a, d.g, keep));
      b = lanes::divide_by_255(simd::multiply_add_small(b, a, d.b, keep));
      a = lanes::divide_by_255(simd::multiply_add_small(a, a, d.a, keep));
    } else if constexpr (kBlend == BlendMode::kAdditive) {
      const lanes::Channels d = lanes::unpack(kFormat, old);
      r = lanes::add_saturate(r, d.r);
      g = lanes::add_saturate(g, d.g);
      b = lanes::add_saturate(b, d.b);
      if constexpr (kNeedsAlpha) a = lanes::add_saturate(a, d.a);
    }
    store(lanes::pack(kFormat, r, g, b, a), old);
  };

  // Along a row an edge's folded value is K + step_x·column, so the columns where it is >= 0 form
  // one interval, bounded where K + step_x·column crosses 0. A band's bounds (the union over its
  // rows) come from one float multiply per edge, truncated and widened by a column (the float error
  // is far below one column). They only choose which blocks to visit: the exact edge test still
  // decides every pixel.
  const FoldedEdge* const all_edges[3] = {&e0, &e1, &e2};
  float inverse_step_x[3];
  for (int e = 0; e < 3; ++e) {
    inverse_step_x[e] = all_edges[e]->step_x != 0 ? 1.0f / static_cast<float>(all_edges[e]->step_x) : 0.0f;
  }
  const float column_limit = static_cast<float>(width) + 2.0f;
  auto band_columns = [&](int row, int& first, int& last) {
    first = 0;
    last = width - 1;
    for (int e = 0; e < 3; ++e) {
      const FoldedEdge& edge = *all_edges[e];
      const int64_t top = int64_t{edge.row_start} + int64_t{row} * edge.step_y;
      // The band's row that reaches furthest along the edge.
      const int64_t reach = std::max(top, top + int64_t{edge.step_y} * (kBlockHeight - 1));
      if (edge.step_x == 0) {
        if (reach < 0) first = width;  // outside along the whole band
        continue;
      }
      const float crossing = std::clamp(static_cast<float>(-reach) * inverse_step_x[e], -2.0f, column_limit);
      const int column = static_cast<int>(crossing);
      if (edge.step_x > 0) {
        first = std::max(first, column - 1);
      } else {
        last = std::min(last, column + 1);
      }
    }
  };

  for (int row = 0; row < height; row += kBlockHeight) {
    int first = 0;
    int last = 0;
    band_columns(row, first, last);
    if (first > last) continue;
    const Band band = begin_band(row);
    I32 k0 = edge_at(e0, lane_offset0, row, first);
    I32 k1 = edge_at(e1, lane_offset1, row, first);
    I32 k2 = edge_at(e2, lane_offset2, row, first);
    Values values;
    values_at(row, first, values);
    for (int column = first; column <= last; column += kBlockWidth) {
      shade(band, column, values, (k0 | k1 | k2) >= 0);
      k0 += e0.step_x * kBlockWidth;
      k1 += e1.step_x * kBlockWidth;
      k2 += e2.step_x * kBlockWidth;
      for (int i = 0; i < kInterpolantCount; ++i) {
        if (kUsed(i)) values[i] += block_step[i];
      }
    }
  }
  job.stats.fragments_written += lanes::sum(written);
}

/// The kernels of one texturing mode for the given depth tests and formats: every blend mode with
/// and without the secondary colour, as table entries.
template <Texturing kTexturing, DepthTest... kDepthTests>
struct KernelSet {
  template <PixelFormat... kFormats>
  static constexpr auto entries() {
    constexpr size_t kCount = sizeof...(kDepthTests) * sizeof...(kFormats) * 6;
    std::array<KernelEntry, kCount> out{};
    size_t n = 0;
    auto add_format = [&]<DepthTest kDepth, PixelFormat kFormat>() {
      auto add = [&]<BlendMode kBlend, bool kSecondary>() {
        out[n++] = {{kFormat, kBlend, kSecondary, kDepth, kTexturing},
                    &fill_with<kFormat, kBlend, kSecondary, kDepth, kTexturing>};
      };
      add.template operator()<BlendMode::kOff, false>();
      add.template operator()<BlendMode::kOff, true>();
      add.template operator()<BlendMode::kAlpha, false>();
      add.template operator()<BlendMode::kAlpha, true>();
      add.template operator()<BlendMode::kAdditive, false>();
      add.template operator()<BlendMode::kAdditive, true>();
    };
    auto add_depth = [&]<DepthTest kDepth>() { (add_format.template operator()<kDepth, kFormats>(), ...); };
    (add_depth.template operator()<kDepthTests>(), ...);
    return out;
  }
};

/// A table indexed by kernel_slot() over `entries` (nullptr where no kernel is compiled).
template <size_t kCount>
constexpr std::array<KernelFunction, kKernelSlots> slot_table(
    const std::array<KernelEntry, kCount>& entries) {
  std::array<KernelFunction, kKernelSlots> table{};
  for (const KernelEntry& e : entries) table[static_cast<size_t>(kernel_slot(e.key))] = e.fill;
  return table;
}

}  // namespace gazelight::raster::detail::blocks
