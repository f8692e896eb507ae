// Bit-exactness helpers for tests that render the same triangles two ways (scalar against vector
// fill, immediate against tile-binned): random clip-space triangles, a test texture, and a frame
// comparison that reports both frames' hashes and the first differing pixel.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gazelight/raster/texture.hpp"
#include "gazelight/raster/vertex.hpp"

namespace gazelight::test {

/// `count` random triangles (3·count vertices) with clip coordinates within ±reach·w, depths beyond
/// the near and far planes (clipping) and colours outside [0, 1] (clamping).
std::vector<raster::ClipVertex> random_clip_triangles(std::mt19937& rng, int count, float reach);

/// Combination (func 0..7, variant 0..5) of the states the bit-exactness tests walk for a
/// width × height target: every depth function, blend, cull mode and texture environment, depth
/// test and write on and off, scissor, secondary colour, a viewport reaching past the target, and
/// the bilinear filter for variant 4. The caller picks the texture (variants 3..5) and its wrap.
raster::RenderState combination_state(int func, int variant, int width, int height);

/// A 16×16 checker with varying colour and alpha.
raster::Texture checker_texture();

/// FNV-1a over the colour bytes and the depth values: one number to compare in a failure message.
uint64_t frame_hash(const raster::ColorBuffer& color, const raster::DepthBuffer& depth);

/// Fails the current test unless colour and depth are identical, naming `what`, both hashes
/// (labelled `reference_name` and `candidate_name`) and the first differing pixel.
void expect_identical_frames(const raster::ColorBuffer& reference_color,
                             const raster::DepthBuffer& reference_depth,
                             const raster::ColorBuffer& candidate_color,
                             const raster::DepthBuffer& candidate_depth, const std::string& what,
                             const std::string& reference_name, const std::string& candidate_name);

}  // namespace gazelight::test
