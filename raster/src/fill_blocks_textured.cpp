// The block fill's textured kernels (fill_blocks_kernel.hpp): nearest and bilinear into every
// format with the depth test off or any function (one switch per block, next to a texture sample),
// and bilinear from power-of-two repeating textures into XRGB8888 (the engine's eyes) without the
// per-block wrap branches, with LESS compiled in too. A file of its own so that the untextured and
// textured halves compile in parallel.
#include "fill_blocks_kernel.hpp"

namespace gazelight::raster::detail::blocks {
namespace {

constexpr auto kNearest = KernelSet<Texturing::kNearest, DepthTest::kOff, DepthTest::kOther>::entries<
    PixelFormat::kRgba8888, PixelFormat::kXrgb8888, PixelFormat::kRgb565>();
constexpr auto kBilinear = KernelSet<Texturing::kBilinear, DepthTest::kOff, DepthTest::kOther>::entries<
    PixelFormat::kRgba8888, PixelFormat::kXrgb8888, PixelFormat::kRgb565>();
constexpr auto kBilinearRepeat = KernelSet<Texturing::kBilinearRepeat, DepthTest::kOff, DepthTest::kLess,
                                           DepthTest::kOther>::entries<PixelFormat::kXrgb8888>();

constexpr auto kAll = [] {
  std::array<KernelEntry, kNearest.size() + kBilinear.size() + kBilinearRepeat.size()> all{};
  size_t n = 0;
  for (const auto* set : {kNearest.data(), kBilinear.data()}) {
    for (size_t i = 0; i < kNearest.size(); ++i) all[n++] = set[i];
  }
  for (const KernelEntry& e : kBilinearRepeat) all[n++] = e;
  return all;
}();
static_assert(kNearest.size() == kBilinear.size());

constexpr auto kSlots = slot_table(kAll);

}  // namespace

std::span<const KernelEntry> textured_kernels() {
  return kAll;
}

KernelFunction find_textured_kernel(const FillKernelKey& key) {
  return kSlots[static_cast<size_t>(kernel_slot(key))];
}

}  // namespace gazelight::raster::detail::blocks
