// The block fill's entry (fill_blocks_kernel.hpp has the kernel): folds the edges into lanes,
// picks the depth test, and fills untextured triangles here; textured ones go to
// fill_blocks_textured.cpp.
#include "fill_blocks_kernel.hpp"

namespace gazelight::raster::detail {
namespace {

using blocks::DepthTest;
using blocks::Texturing;

template <DepthTest kDepthTest>
void fill_untextured(const blocks::BlockJob& job) {
  blocks::fill_with_format<kDepthTest, Texturing::kNone>(job);
}

}  // namespace

bool fill_triangle_blocks(const RenderState& state, const TriangleSetup& t, const ClipRect& rect,
                          const RenderTarget& target, DrawStats& stats) {
  lanes::FoldedEdge edges[3];
  // A band's last block reaches up to 3 columns past the box, and its rows one row past it.
  for (int i = 0; i < 3; ++i) {
    if (!lanes::fold_edge(t.edges[i], t.width + 2 * blocks::kBlockWidth, t.height + blocks::kBlockHeight,
                          edges[i]))
      return false;
  }
  DepthTest depth = DepthTest::kOff;
  if (state.depth_test && target.depth.values != nullptr) {
    depth = state.depth_func == DepthFunc::kLess     ? DepthTest::kLess
            : state.depth_func == DepthFunc::kLequal ? DepthTest::kLequal
                                                     : DepthTest::kOther;
  }
  if (state.texture != nullptr) {
    const lanes::LaneTexture texture = lanes::make_lane_texture(*state.texture, state.sampler);
    blocks::fill_textured({state, t, rect, target, edges, texture, stats}, depth);
    return true;
  }
  const blocks::BlockJob job{state, t, rect, target, edges, lanes::LaneTexture{}, stats};
  switch (depth) {
    case DepthTest::kOff:
      fill_untextured<DepthTest::kOff>(job);
      break;
    case DepthTest::kLess:
      fill_untextured<DepthTest::kLess>(job);
      break;
    case DepthTest::kLequal:
      fill_untextured<DepthTest::kLequal>(job);
      break;
    case DepthTest::kOther:
      fill_untextured<DepthTest::kOther>(job);
      break;
  }
  return true;
}

}  // namespace gazelight::raster::detail
