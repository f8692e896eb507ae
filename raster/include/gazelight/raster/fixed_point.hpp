// Fixed-point formats of the rasterizer, defined once here.
//
// Window coordinates are snapped to signed integers with kSubpixelBits fractional bits (24.8 in an int32_t).
// The guard band (see clipper.hpp) and the maximum viewport bound every snapped coordinate by
// kMaxCoordinateSubpixels, which fixes the bit budget of triangle setup:
//   |x|, |y|             < 2^23   (kMaxCoordinateSubpixels, 32768 pixels)
//   edge coefficients    < 2^24   (difference of two coordinates)
//   edge function values < 2^49   (two products of 2^24 × 2^24 terms plus a constant)
// so every edge function is evaluated exactly in int64_t, with 14 bits to spare.
// The pixel stage's formats (depth, perspective, colour and texel planes) are in
// src/triangle_setup.hpp and docs/architecture.md.
#pragma once

#include <cstdint>

namespace gazelight::raster {

/// Fractional bits of a snapped window coordinate (1/256 pixel, as Mesa's llvmpipe).
inline constexpr int kSubpixelBits = 8;
/// One pixel in subpixel units.
inline constexpr int32_t kSubpixelOne = 1 << kSubpixelBits;
/// Offset of a pixel's sample point (its centre) from its corner, in subpixel units.
inline constexpr int32_t kPixelCentre = kSubpixelOne / 2;
/// Every snapped coordinate lies strictly inside ±kMaxCoordinateSubpixels.
inline constexpr int32_t kMaxCoordinateSubpixels = 1 << 23;
/// Largest viewport width or height, in pixels, that the guard band keeps inside the bit budget.
inline constexpr int kMaxViewportSize = 4096;
/// Largest render target dimension in pixels (a viewport may start anywhere inside it).
inline constexpr int kMaxTargetSize = 4096;

/// Depth is stored in kDepthBits bits of a uint32_t: window depth z in [0, 1] is z · 2^kDepthBits,
/// so 1.0 is kDepthMax. The two spare bits are the headroom of the fill's 32-bit depth planes.
inline constexpr int kDepthBits = 30;
/// Stored depth of window depth 1.0 (the far plane, and the cleared buffer).
inline constexpr uint32_t kDepthMax = uint32_t{1} << kDepthBits;

/// Fraction bits of a texel coordinate in the pixel stage: u = s · width in 1/256 texel, whose low
/// 8 bits are the bilinear weight (the sub-texel precision GL hardware uses).
inline constexpr int kTexelFractionBits = 8;
inline constexpr int32_t kTexelFractionOne = 1 << kTexelFractionBits;
/// Texel coordinates are held inside ±2^22 texels (after whole periods of a repeating texture are
/// removed), so that with their fraction bits they fit an int32_t with a bit to spare.
inline constexpr double kMaxTexelCoordinate = 4194304.0;

}  // namespace gazelight::raster
