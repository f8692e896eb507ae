// The block fill for textured triangles (fill_blocks_kernel.hpp): nearest or bilinear, every
// format, blend and secondary colour compiled in; the depth test compiles in only on or off (the
// comparison is one switch per block, next to a texture sample), which halves this file's code.
// Bilinear sampling of power-of-two repeat textures into XRGB8888 (the engine's eyes) has its own
// kernels without the per-block wrap branches (and with the depth function kLess compiled in).
#include "fill_blocks_kernel.hpp"

namespace gazelight::raster::detail::blocks {
namespace {

template <Texturing kTexturing>
void fill_filtered(const BlockJob& job, DepthTest depth) {
  if (depth == DepthTest::kOff) {
    fill_with_format<DepthTest::kOff, kTexturing>(job);
  } else {
    fill_with_format<DepthTest::kOther, kTexturing>(job);
  }
}

}  // namespace

void fill_textured(const BlockJob& job, DepthTest depth) {
  if (job.state.sampler.filter == TextureFilter::kNearest) {
    fill_filtered<Texturing::kNearest>(job, depth);
  } else if (job.target.color.format == PixelFormat::kXrgb8888 && lanes::repeats_power_of_two(job.texture)) {
    // The engine's eyes are XRGB8888 and repeat is GL's default wrap: this pair gets kernels without
    // the per-block wrap branches (only for that format, to keep the variants few).
    // GL's default depth function compiles in too.
    if (depth == DepthTest::kOff) {
      fill_with_blend<PixelFormat::kXrgb8888, DepthTest::kOff, Texturing::kBilinearRepeat>(job);
    } else if (depth == DepthTest::kLess) {
      fill_with_blend<PixelFormat::kXrgb8888, DepthTest::kLess, Texturing::kBilinearRepeat>(job);
    } else {
      fill_with_blend<PixelFormat::kXrgb8888, DepthTest::kOther, Texturing::kBilinearRepeat>(job);
    }
  } else {
    fill_filtered<Texturing::kBilinear>(job, depth);
  }
}

}  // namespace gazelight::raster::detail::blocks
