#include "bench_foveation.hpp"

#include <array>
#include <memory>

#include "bench_frames.hpp"
#include "gazelight/engine/eye_workers.hpp"
#include "gazelight/engine/foveation_check.hpp"

namespace gazelight::apps {

Result<FoveationCheckRow> check_foveation(const std::string& scene_path, const hmd::HmdProfile& profile,
                                          const engine::FoveationSettings& settings, bool level_of_detail,
                                          int first, int count) {
  std::array<std::unique_ptr<engine::EyeWorkers>, 2> workers;  // full resolution, foveated
  for (std::unique_ptr<engine::EyeWorkers>& w : workers) {
    Result<std::unique_ptr<engine::EyeWorkers>> loaded =
        engine::EyeWorkers::load(scene_path, profile.eye_width, profile.eye_height, 1, kBenchEyeFormat);
    if (!loaded.ok()) return loaded.error();
    w = std::move(loaded.value());
    for (int eye = 0; eye < 2; ++eye)
      w->loop(eye).set_level_of_detail(level_of_detail && w->loop(eye).level_of_detail());
  }
  if (Status s = workers[1]->set_foveation(settings); !s) return s.error();

  FoveationCheckRow row;
  engine::FoveationComparison total;
  const int last = first + std::max(count, 1) - 1;
  for (const int frame : {first, first + (last - first) / 2, last}) {
    const double t = bench_frame_time(workers[0]->loop(0), frame);
    const StereoCameras eyes = bench_eye_cameras(workers[0]->loop(0), t, profile);
    for (std::unique_ptr<engine::EyeWorkers>& w : workers) w->render(t, eyes.left, eyes.right);
    for (int eye = 0; eye < 2; ++eye) {
      total.add(engine::compare_foveated(workers[0]->color(eye), workers[1]->color(eye),
                                         workers[1]->foveated(eye)->inset(), settings.seam_px));
    }
    ++row.frames;
  }
  row.inset_pixels = total.inset_pixels;
  row.inset_differing = total.inset_differing;
  row.periphery_psnr_db = total.periphery_psnr_db();
  return row;
}

}  // namespace gazelight::apps
