// The block fill for textured triangles (fill_blocks_kernel.hpp): nearest or bilinear, every
// format, blend and secondary colour compiled in; the depth test compiles in only on or off (the
// comparison is one switch per block, next to a texture sample), which halves this file's code.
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
  } else {
    fill_filtered<Texturing::kBilinear>(job, depth);
  }
}

}  // namespace gazelight::raster::detail::blocks
