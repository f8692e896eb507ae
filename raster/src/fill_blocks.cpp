// The block fill's entry (fill_blocks_kernel.hpp has the kernel): chooses the kernel for the draw
// (fill_kernel_key(), the one place that does), folds the edges into lanes and calls it. The
// untextured kernels are compiled here, the textured ones in fill_blocks_textured.cpp.
#include <cstdio>
#include <vector>

#include "fill_blocks_kernel.hpp"

namespace gazelight::raster {
namespace detail::blocks {
namespace {

constexpr auto kUntextured =
    KernelSet<Texturing::kNone, DepthTest::kOff, DepthTest::kLess, DepthTest::kLequal, DepthTest::kOther>::
        entries<PixelFormat::kRgba8888, PixelFormat::kXrgb8888, PixelFormat::kRgb565>();
constexpr auto kUntexturedSlots = slot_table(kUntextured);

}  // namespace

std::span<const KernelEntry> untextured_kernels() {
  return kUntextured;
}

}  // namespace detail::blocks

namespace {

using detail::blocks::DepthTest;
using detail::blocks::Texturing;

FillKernelKey key_for(const RenderState& state, PixelFormat format, bool has_depth,
                      const detail::lanes::LaneTexture* texture) {
  FillKernelKey key{format, state.blend, state.secondary_color, DepthTest::kOff, Texturing::kNone};
  if (state.depth_test && has_depth) {
    key.depth = state.depth_func == DepthFunc::kLess     ? DepthTest::kLess
                : state.depth_func == DepthFunc::kLequal ? DepthTest::kLequal
                                                         : DepthTest::kOther;
  }
  if (texture == nullptr) return key;
  if (state.sampler.filter == TextureFilter::kNearest) {
    key.texturing = Texturing::kNearest;
  } else if (format == PixelFormat::kXrgb8888 && detail::lanes::repeats_power_of_two(*texture)) {
    key.texturing = Texturing::kBilinearRepeat;
  } else {
    key.texturing = Texturing::kBilinear;
  }
  // Textured kernels compile in LESS only for power-of-two repeat, and LEQUAL for none.
  if (key.depth == DepthTest::kLequal ||
      (key.depth == DepthTest::kLess && key.texturing != Texturing::kBilinearRepeat)) {
    key.depth = DepthTest::kOther;
  }
  return key;
}

}  // namespace

std::span<const FillKernelKey> fill_kernel_keys() {
  static const auto kKeys = [] {
    std::vector<FillKernelKey> all;
    for (auto set : {detail::blocks::untextured_kernels(), detail::blocks::textured_kernels()}) {
      for (const detail::blocks::KernelEntry& e : set) all.push_back(e.key);
    }
    return all;
  }();
  return kKeys;
}

FillKernelKey fill_kernel_key(const RenderState& state, const RenderTarget& target) {
  if (state.texture == nullptr)
    return key_for(state, target.color.format, target.depth.values != nullptr, nullptr);
  const detail::lanes::LaneTexture texture = detail::lanes::make_lane_texture(*state.texture, state.sampler);
  return key_for(state, target.color.format, target.depth.values != nullptr, &texture);
}

std::string fill_kernel_name(const FillKernelKey& key) {
  static constexpr const char* kBlend[] = {"off", "alpha", "additive", "factors"};
  static constexpr const char* kDepth[] = {"off", "less", "lequal", "other"};
  static constexpr const char* kTexturing[] = {"none", "nearest", "bilinear", "bilinear-repeat"};
  char text[128];
  std::snprintf(text, sizeof text, "%s blend=%s secondary=%d depth=%s texturing=%s",
                std::string(pixel_format_name(key.format)).c_str(), kBlend[static_cast<int>(key.blend)],
                key.secondary_color ? 1 : 0, kDepth[static_cast<int>(key.depth)],
                kTexturing[static_cast<int>(key.texturing)]);
  return text;
}

namespace detail {

bool fill_triangle_blocks(const RenderState& state, const TriangleSetup& t, const ClipRect& rect,
                          const RenderTarget& target, DrawStats& stats) {
  if (!block_fill_covers(state)) return false;  // no kernel has the state
  lanes::FoldedEdge edges[3];
  // A band's last block reaches up to 3 columns past the box, and its rows one row past it.
  for (int i = 0; i < 3; ++i) {
    if (!lanes::fold_edge(t.edges[i], t.width + 2 * blocks::kBlockWidth, t.height + blocks::kBlockHeight,
                          edges[i]))
      return false;
  }
  const bool has_depth = target.depth.values != nullptr;
  if (state.texture == nullptr) {
    const FillKernelKey key = key_for(state, target.color.format, has_depth, nullptr);
    blocks::kUntexturedSlots[static_cast<size_t>(blocks::kernel_slot(key))](
        {state, t, rect, target, edges, lanes::LaneTexture{}, stats});
    return true;
  }
  const lanes::LaneTexture texture = lanes::make_lane_texture(*state.texture, state.sampler);
  const FillKernelKey key = key_for(state, target.color.format, has_depth, &texture);
  blocks::find_textured_kernel(key)({state, t, rect, target, edges, texture, stats});
  return true;
}

}  // namespace detail
}  // namespace gazelight::raster
