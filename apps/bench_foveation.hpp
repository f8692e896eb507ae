// `gazelight bench --foveation`: the foveated eyes checked against full-resolution renders of the
// same frames (the inset's interior must be the same pixels; the periphery's PSNR is reported).
#pragma once

#include <string>

#include "bench_report.hpp"
#include "gazelight/core/result.hpp"
#include "gazelight/engine/foveated_eye.hpp"
#include "gazelight/hmd/profile.hpp"

namespace gazelight::apps {

/// Frames `first`, the middle one and the last of [first, first + count) through two fresh pairs of
/// eyes of `scene_path` — one full resolution, one foveated with `settings` — with levels of detail
/// on or off as given; both see the same frames in the same order, so their full-resolution
/// selections agree.
Result<FoveationCheckRow> check_foveation(const std::string& scene_path, const hmd::HmdProfile& profile,
                                          const engine::FoveationSettings& settings, bool level_of_detail,
                                          int first, int count);

}  // namespace gazelight::apps
