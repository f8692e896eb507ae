// Per-draw render state: the fixed-function choices a draw call makes, as GL 1.x names them.
#pragma once

#include <cmath>
#include <cstdint>

#include "gazelight/raster/texture.hpp"

namespace gazelight::raster {

/// GL's depth comparison functions; a fragment passes when `fragment FUNC stored` holds.
enum class DepthFunc : uint8_t { kNever, kLess, kLequal, kEqual, kGreater, kGequal, kNotequal, kAlways };

/// The depth step one unit of polygon offset moves: 2^−24, the resolution of a 24-bit depth buffer
/// (what GL programs are told they have).
inline constexpr double kPolygonOffsetUnit = 1.0 / 16777216.0;

/// GL's comparison functions are the same for the alpha test as for the depth test.
using AlphaFunc = DepthFunc;

/// Which faces are discarded. Front faces are counter-clockwise on screen (GL's default glFrontFace).
enum class CullMode : uint8_t { kNone, kBack, kFront };

/// Framebuffer blending.
enum class BlendMode : uint8_t {
  kOff,
  /// GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA.
  kAlpha,
  /// GL_ONE, GL_ONE (saturating).
  kAdditive,
  /// Any other pair of GL blend factors: RenderState::blend_source and blend_destination.
  kFactors,
};

/// GL's blend factors (GL ES 1.1 table 4.1). Destination alpha is 1 in formats without alpha.
enum class BlendFactor : uint8_t {
  kZero,
  kOne,
  kSrcColor,
  kOneMinusSrcColor,
  kDstColor,
  kOneMinusDstColor,
  kSrcAlpha,
  kOneMinusSrcAlpha,
  kDstAlpha,
  kOneMinusDstAlpha,
  /// min(As, 1 − Ad) for the colour, 1 for alpha.
  kSrcAlphaSaturate,
};

/// GL's logic operations on the stored bits (s: the fragment, d: the target), in GL's order.
enum class LogicOp : uint8_t {
  kClear,         // 0
  kAnd,           // s & d
  kAndReverse,    // s & ~d
  kCopy,          // s: no logic op
  kAndInverted,   // ~s & d
  kNoop,          // d
  kXor,           // s ^ d
  kOr,            // s | d
  kNor,           // ~(s | d)
  kEquiv,         // ~(s ^ d)
  kInvert,        // ~d
  kOrReverse,     // s | ~d
  kCopyInverted,  // ~s
  kOrInverted,    // ~s | d
  kNand,          // ~(s & d)
  kSet,           // all ones
};

/// Which channels glColorMask lets through: a bit per channel.
enum ColorWriteBits : uint8_t {
  kWriteRed = 1,
  kWriteGreen = 2,
  kWriteBlue = 4,
  kWriteAlpha = 8,
  kWriteAll = 15,
};

/// GL's texture environment modes for an RGBA texture (GL 1.5 table 3.22).
enum class TexEnv : uint8_t {
  /// C = Ct, A = At.
  kReplace,
  /// C = Cf·Ct, A = Af·At.
  kModulate,
  /// C = Cf·(1 − At) + Ct·At, A = Af.
  kDecal,
  /// C = Cf + Ct (saturated), A = Af·At.
  kAdd,
  /// C = Cf·(1 − Ct) + Cc·Ct with Cc RenderState::tex_env_color, A = Af·At.
  kBlend,
};

/// Which implementation fills pixels. Both produce identical bits; the scalar one is the
/// specification and stays selectable for checking the other.
enum class FillPath : uint8_t {
  kScalar,
  /// Several pixels per step on the CPU's vector unit (4 lanes, 8 with AVX2).
  kVector,
};

/// A rectangle of pixels in a render target, origin at the top-left pixel.
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

/// The pixels both rectangles cover (width or height 0 when none).
inline PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  const int x0 = a.x > b.x ? a.x : b.x;
  const int y0 = a.y > b.y ? a.y : b.y;
  const int x1 = a.x + a.width < b.x + b.width ? a.x + a.width : b.x + b.width;
  const int y1 = a.y + a.height < b.y + b.height ? a.y + a.height : b.y + b.height;
  return {x0, y0, x1 > x0 ? x1 - x0 : 0, y1 > y0 ? y1 - y0 : 0};
}

struct RenderState {
  /// Where normalised device coordinates land: NDC (−1, +1) is the top-left corner of the rect.
  PixelRect viewport;
  /// GL's glDepthRange.
  float depth_near = 0.0f;
  float depth_far = 1.0f;
  /// Pixels outside the scissor rect are never written (GL_SCISSOR_TEST).
  bool scissor_enabled = false;
  PixelRect scissor;

  CullMode cull = CullMode::kNone;
  bool depth_test = true;
  DepthFunc depth_func = DepthFunc::kLess;
  bool depth_write = true;
  /// GL_POLYGON_OFFSET_FILL: each triangle's window depth moves by factor · m + units · r, with m
  /// the larger of |∂z/∂x| and |∂z/∂y| over the triangle and r = kPolygonOffsetUnit.
  bool polygon_offset = false;
  float polygon_offset_factor = 0.0f;
  float polygon_offset_units = 0.0f;
  BlendMode blend = BlendMode::kOff;
  /// The factors of BlendMode::kFactors: result = source · blend_source + destination ·
  /// blend_destination, each channel rounded once and saturated.
  BlendFactor blend_source = BlendFactor::kOne;
  BlendFactor blend_destination = BlendFactor::kZero;
  /// GL_COLOR_LOGIC_OP: anything but kCopy combines the fragment with the target's bits in the
  /// target's format, in place of blending.
  LogicOp logic_op = LogicOp::kCopy;
  /// The channels written (ColorWriteBits); channels left out keep what the target holds.
  uint8_t color_write_mask = kWriteAll;

  /// GL_ALPHA_TEST: a fragment whose alpha fails `alpha_func` against `alpha_reference` is
  /// discarded before it writes colour or depth.
  bool alpha_test = false;
  AlphaFunc alpha_func = AlphaFunc::kAlways;
  /// GL's reference value clamped to [0, 1], in 1/255 with 8 fraction bits (round(ref · 255 · 256)),
  /// so that an 8-bit alpha a is compared exactly as a · 256 against it.
  uint16_t alpha_reference = 0;

  /// Null disables texturing.
  const Texture* texture = nullptr;
  Sampler sampler;
  TexEnv tex_env = TexEnv::kModulate;
  /// GL_TEXTURE_ENV_COLOR, for TexEnv::kBlend.
  Rgba8 tex_env_color{};

  /// Adds the interpolated secondary colour after texturing (GL_SEPARATE_SPECULAR_COLOR).
  bool secondary_color = false;
  /// GL_FOG: after the secondary colour, the colour becomes f · C + (1 − f) · fog_color with f the
  /// interpolated ClipVertex::fog as an 8-bit level (GL's fog factor computed per vertex, which GL
  /// allows); alpha is unchanged.
  bool fog = false;
  Rgba8 fog_color{};
  /// Back-facing triangles take ClipVertex::back_color and back_secondary (two-sided lighting).
  bool two_sided = false;

  /// The block fill covers the common states (gazelight/raster/fill_kernels.hpp); draws with fog,
  /// the alpha test, BlendMode::kFactors, a logic op, TexEnv::kAdd or kBlend, or a partial colour
  /// mask fill with the scalar path whatever this says.
  FillPath fill_path = FillPath::kVector;
};

/// round(ref · 255 · 256) of GL's alpha reference `ref` (clamped to [0, 1]).
inline uint16_t alpha_reference_from_unit(float ref) {
  const float clamped = ref > 0.0f ? (ref < 1.0f ? ref : 1.0f) : 0.0f;  // NaN → 0
  return static_cast<uint16_t>(std::lround(clamped * (255.0f * 256.0f)));
}

}  // namespace gazelight::raster
