// The block fill's kernels, enumerable: which compiled variant a draw uses, and the list of all of
// them (for tests that must reach every one, and for profiles that name them).
//
// A kernel is the block fill (FillPath::kVector) instantiated for one combination of the choices
// below; everything else in a RenderState (depth function beyond the compiled-in ones, write mask,
// texture environment, wrap modes, culling, two-sided colours) is decided at run time inside it.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "gazelight/raster/pixel_format.hpp"
#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::raster {

/// How a kernel tests depth: not at all, with LESS or LEQUAL compiled in, or with any function.
enum class KernelDepth : uint8_t { kOff, kLess, kLequal, kOther };

/// How a kernel samples the texture. kBilinearRepeat: bilinear from a texture that repeats on both
/// axes with power-of-two sizes below 2^15, into XRGB8888 (the engine's eyes).
enum class KernelTexturing : uint8_t { kNone, kNearest, kBilinear, kBilinearRepeat };

struct FillKernelKey {
  PixelFormat format = PixelFormat::kRgba8888;
  BlendMode blend = BlendMode::kOff;
  bool secondary_color = false;
  KernelDepth depth = KernelDepth::kOff;
  KernelTexturing texturing = KernelTexturing::kNone;
  friend bool operator==(const FillKernelKey&, const FillKernelKey&) = default;
};

/// Whether the block fill draws `state` at all. It does not for fog, the alpha test,
/// BlendMode::kFactors, a logic op, the ADD or BLEND texture environment or a partial colour write
/// mask: those draws fill with the scalar path (the
/// specification), as rarer states that do not pay for more compiled kernels.
constexpr bool block_fill_covers(const RenderState& state) {
  return !state.fog && !state.alpha_test && state.blend != BlendMode::kFactors &&
         state.logic_op == LogicOp::kCopy && state.color_write_mask == kWriteAll &&
         (state.texture == nullptr || (state.tex_env != TexEnv::kAdd && state.tex_env != TexEnv::kBlend));
}

/// Every kernel the block fill has, each once.
std::span<const FillKernelKey> fill_kernel_keys();

/// The kernel a draw with `state` into `target` uses (whether or not its fill path is kVector).
/// Textured kernels compile in LESS only for kBilinearRepeat and LEQUAL for none: other depth
/// functions map to kOther.
FillKernelKey fill_kernel_key(const RenderState& state, const RenderTarget& target);

/// "xrgb8888 blend=off secondary=0 depth=less texturing=bilinear-repeat", for messages.
std::string fill_kernel_name(const FillKernelKey& key);

}  // namespace gazelight::raster
