#include "bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include <nlohmann/json.hpp>

#include "gazelight/platform/image_io.hpp"

namespace gazelight::apps {
namespace {

std::string format(const char* pattern, double a, double b, double c) {
  char line[128];
  std::snprintf(line, sizeof line, pattern, a, b, c);
  return line;
}

nlohmann::json to_json(const Percentiles& p) {
  return {{"p50_ms", p.p50}, {"p99_ms", p.p99}, {"max_ms", p.max}, {"frames", p.count}};
}

std::string format_tracker_latency(const BenchReport& r) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line,
                "\ntracker latency (ms per stereo frame, one pose per frame, frames paced at %.0f Hz)\n",
                r.refresh_hz);
  out += line;
  for (const TrackerLatencyRow& row : r.tracker_latency) {
    std::snprintf(line, sizeof line, "  %s\n", row.source.c_str());
    out += line;
    if (!row.failure.empty()) {
      out += "    not measured: " + row.failure + "\n";
      continue;
    }
    const std::pair<const char*, const Percentiles*> intervals[] = {
        {"tracker read -> pose latched", &row.sample_to_latch},
        {"pose latched -> present returned", &row.latch_to_present},
        {"tracker read -> present returned", &row.sample_to_present}};
    for (const auto& [name, p] : intervals) {
      std::snprintf(line, sizeof line, "    %-34s p50 %8.3f  p99 %8.3f  max %8.3f\n", name, p->p50, p->p99,
                    p->max);
      out += line;
    }
    std::snprintf(line, sizeof line, "    %zu frames, eyes on %d thread%s, %llu tracker faults\n",
                  row.sample_to_latch.count, row.render_threads, row.render_threads > 1 ? "s" : "",
                  static_cast<unsigned long long>(row.faults));
    out += line;
  }
  out +=
      "Tracker read: the driver's stamp, when the read that completed the record returned (replay: the\n"
      "sample's due time). Present: both eyes copied into the side-by-side scan-out (no display wait).\n";
  return out;
}

std::string format_video(const BenchReport& r) {
  std::string out;
  char line[512];
  for (const VideoTextureRow& row : r.video) {
    std::snprintf(line, sizeof line, "\nlive video texture: %s", row.device.c_str());
    out += line;
    if (!row.failure.empty()) {
      out += "\n  not measured: " + row.failure + "\n";
      continue;
    }
    std::snprintf(line, sizeof line, " (%s %dx%d, capture at %.0f Hz), eyes on %d thread%s\n",
                  row.fourcc.c_str(), row.width, row.height, row.capture_rate_hz, row.render_threads,
                  row.render_threads > 1 ? "s" : "");
    out += line;
    char title[64];
    std::snprintf(title, sizeof title, "  frames paced at the HMD's %.0f Hz", r.refresh_hz);
    std::snprintf(line, sizeof line, "%-34s %9s %9s %9s\n", title, "p50 ms", "p99 ms", "max ms");
    out += line;
    for (const StageRow& s : row.stages) {
      std::snprintf(line, sizeof line, "  %-32s", s.stage.c_str());
      out += line + format(" %9.3f %9.3f %9.3f\n", s.ms.p50, s.ms.p99, s.ms.max);
    }
    const std::pair<const char*, const Percentiles*> extra_rows[] = {
        {"video texture, new frames", &row.update_new_frames},
        {"video frame age, every frame", &row.age_every_frame},
        {"video frame age, new frames", &row.age_new_frames}};
    for (const auto& [name, p] : extra_rows) {
      std::snprintf(line, sizeof line, "  %-32s", name);
      out += line + format(" %9.3f %9.3f %9.3f\n", p->p50, p->p99, p->max);
    }
    const uint64_t frames = row.new_frames + row.repeated_frames;
    std::snprintf(
        line, sizeof line,
        "  %llu frames at %.0f Hz: %llu showed a new video frame, %llu repeated one; %llu heap "
        "allocations%s; capture: %llu frames, %llu corrupt, %llu faults\n",
        static_cast<unsigned long long>(frames), r.refresh_hz,
        static_cast<unsigned long long>(row.new_frames), static_cast<unsigned long long>(row.repeated_frames),
        static_cast<unsigned long long>(row.allocations),
        r.allocations_counted ? "" : " (not counted: sanitizer build)",
        static_cast<unsigned long long>(row.captured_frames),
        static_cast<unsigned long long>(row.corrupt_frames), static_cast<unsigned long long>(row.faults));
    out += line;
  }
  out +=
      "Video texture: RunVideoSources::update(), the newest frame taken from the capture's exchange and\n"
      "converted into the scene texture (+ mean luminance), as `gazelight run --video` does per frame.\n"
      "Video frame age: the driver's capture stamp (V4L2 buffer timestamp, CLOCK_MONOTONIC) of the frame\n"
      "shown -> present returned (both eyes copied into the side-by-side scan-out, no display wait).\n";
  return out;
}

nlohmann::json video_json(const VideoTextureRow& row) {
  nlohmann::json e = {{"device", row.device}};
  if (!row.failure.empty()) {
    e["failure"] = row.failure;
    return e;
  }
  nlohmann::json stages = nlohmann::json::object();
  for (const StageRow& s : row.stages) stages[s.stage] = to_json(s.ms);
  e["format"] = row.fourcc;
  e["width"] = row.width;
  e["height"] = row.height;
  e["capture_rate_hz"] = row.capture_rate_hz;
  e["paced"] = true;
  e["stages"] = stages;
  e["video_texture_new_frames"] = to_json(row.update_new_frames);
  e["frame_age_every_frame"] = to_json(row.age_every_frame);
  e["frame_age_new_frames"] = to_json(row.age_new_frames);
  e["new_frames"] = row.new_frames;
  e["repeated_frames"] = row.repeated_frames;
  e["allocations"] = row.allocations;
  e["render_threads"] = row.render_threads;
  e["captured_frames"] = row.captured_frames;
  e["corrupt_frames"] = row.corrupt_frames;
  e["faults"] = row.faults;
  return e;
}

std::string format_work(const BenchReport& r) {
  const FrameWorkRow& w = r.work;
  std::string out = "\nwork per stereo frame (mean), levels of detail " + w.level_of_detail + ", " +
                    (w.display_in_display  ? std::string("an inset and a wide view per eye")
                     : w.foveation.empty() ? std::string("full resolution")
                                           : "foveation " + w.foveation) +
                    "\n";
  char line[256];
  std::snprintf(line, sizeof line, "  objects outside the view %5.0f of %.0f\n", w.objects_outside_view,
                w.objects);
  out += line;
  std::snprintf(
      line, sizeof line,
      "  triangles submitted %12.0f\n    facing away %19.0f\n    no area once snapped %10.0f\n"
      "    outside the clip volume %7.0f\n    covering no pixel centre %6.0f\n    rasterized %20.0f\n"
      "  fragments written %14.0f\n",
      w.triangles_submitted, w.triangles_culled, w.triangles_degenerate, w.triangles_clipped_away,
      w.triangles_empty, w.triangles_rasterized, w.fragments_written);
  out += line;
  if (w.level_of_detail == "on") {
    std::snprintf(line, sizeof line, "  objects at level 0 / 1 / 2 / 3: %.1f / %.1f / %.1f / %.1f\n",
                  w.objects_at_level[0], w.objects_at_level[1], w.objects_at_level[2], w.objects_at_level[3]);
    out += line;
  }
  if (r.foveation_check) {
    const FoveationCheckRow& c = *r.foveation_check;
    std::snprintf(line, sizeof line,
                  "  against full resolution (%d frames, both eyes): %llu of %llu inset pixels differ, "
                  "periphery PSNR %.1f dB\n",
                  c.frames, static_cast<unsigned long long>(c.inset_differing),
                  static_cast<unsigned long long>(c.inset_pixels), c.periphery_psnr_db);
    out += line;
  }
  return out;
}

}  // namespace

Percentiles percentiles(std::vector<double> values) {
  Percentiles p;
  p.count = values.size();
  if (values.empty()) return p;
  std::sort(values.begin(), values.end());
  const auto rank = [&](double q) {
    const auto index = static_cast<size_t>(std::ceil(q * static_cast<double>(values.size())));
    return values[std::clamp<size_t>(index, 1, values.size()) - 1];
  };
  p.p50 = rank(0.50);
  p.p99 = rank(0.99);
  p.max = values.back();
  return p;
}

std::string format_report(const BenchReport& r) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line,
                "gazelight bench: %s, HMD %s (2 x %dx%d), %d warm-up + %d measured frames in %d alternating "
                "rounds%s%s\n",
                r.scene.c_str(), r.hmd.c_str(), r.eye_width, r.eye_height, r.warmup_frames, r.frames,
                r.rounds, r.cpus.empty() ? "" : ", CPUs ", r.cpus.c_str());
  out += line;
  for (size_t c = 0; c < r.stages.size(); ++c) {
    std::snprintf(line, sizeof line, "\n%-34s %9s %9s %9s\n", r.stage_titles[c].c_str(), "p50 ms", "p99 ms",
                  "max ms");
    out += line;
    for (const StageRow& s : r.stages[c]) {
      std::snprintf(line, sizeof line, "  %-32s", s.stage.c_str());
      out += line + format(" %9.3f %9.3f %9.3f\n", s.ms.p50, s.ms.p99, s.ms.max);
    }
  }
  if (r.allocations_counted) {
    std::snprintf(line, sizeof line,
                  "\nheap allocations per stereo frame: %g (%llu in all measured frames)\n",
                  r.allocations_per_frame, static_cast<unsigned long long>(r.allocations_total));
  } else {
    std::snprintf(line, sizeof line, "\nheap allocations per stereo frame: not counted (sanitizer build)\n");
  }
  out += line;
  std::snprintf(line, sizeof line, "\n%-34s %9s %9s %9s  %-22s %s\n", "stereo frame", "p50 ms", "p99 ms",
                "max ms", "compared with", "gazelight/Mesa (speed-up)");
  out += line;
  for (const RendererRow& row : r.renderers) {
    std::snprintf(line, sizeof line, "  %-32s", row.name.c_str());
    out += line;
    if (!row.failure.empty()) {
      out += " not measured: " + row.failure + "\n";
      continue;
    }
    out += format(" %9.3f %9.3f %9.3f", row.ms.p50, row.ms.p99, row.ms.max);
    if (!row.is_gazelight && row.ratio > 0.0) {
      std::snprintf(line, sizeof line, "  %-22s %.3f (%.1fx)", row.compared_with.c_str(), row.ratio,
                    1.0 / row.ratio);
      out += line;
    }
    out += "\n";
  }
  out +=
      "\nStage times are summed over both eyes (CPU milliseconds); with two threads the eyes overlap, so "
      "the\n"
      "stereo frame (wall time: pose to present) is shorter than their sum. Mesa rows time GL from the "
      "first\n"
      "call of the frame to glFinish, with the frame's lights computed beforehand.\n";
  out += format_work(r);
  if (!r.tracker_latency.empty()) out += format_tracker_latency(r);
  if (!r.video.empty()) out += format_video(r);
  return out;
}

std::string report_json(const BenchReport& r) {
  nlohmann::json j;
  j["scene"] = r.scene;
  j["hmd"] = r.hmd;
  j["eye_width"] = r.eye_width;
  j["eye_height"] = r.eye_height;
  j["threads"] = r.threads;
  j["warmup_frames"] = r.warmup_frames;
  j["frames"] = r.frames;
  j["rounds"] = r.rounds;
  j["cpus"] = r.cpus;
  nlohmann::json stages = nlohmann::json::array();
  for (size_t c = 0; c < r.stages.size(); ++c) {
    nlohmann::json rows = nlohmann::json::object();
    for (const StageRow& s : r.stages[c]) rows[s.stage] = to_json(s.ms);
    stages.push_back({{"configuration", r.stage_titles[c]}, {"stages", rows}});
  }
  j["gazelight_stages"] = stages;
  j["allocations_counted"] = r.allocations_counted;
  j["allocations_per_frame"] = r.allocations_per_frame;
  nlohmann::json renderers = nlohmann::json::array();
  for (const RendererRow& row : r.renderers) {
    nlohmann::json e = {{"name", row.name}, {"gazelight", row.is_gazelight}};
    if (!row.failure.empty()) {
      e["failure"] = row.failure;
    } else {
      e["frame"] = to_json(row.ms);
      if (!row.is_gazelight) {
        e["compared_with"] = row.compared_with;
        e["gazelight_over_mesa"] = row.ratio;
      }
    }
    renderers.push_back(e);
  }
  j["renderers"] = renderers;
  nlohmann::json work = {{"level_of_detail", r.work.level_of_detail},
                         {"objects", r.work.objects},
                         {"objects_outside_view", r.work.objects_outside_view},
                         {"foveation", r.work.foveation},
                         {"display_in_display", r.work.display_in_display},
                         {"triangles_submitted", r.work.triangles_submitted},
                         {"triangles_culled", r.work.triangles_culled},
                         {"triangles_degenerate", r.work.triangles_degenerate},
                         {"triangles_clipped_away", r.work.triangles_clipped_away},
                         {"triangles_empty", r.work.triangles_empty},
                         {"triangles_rasterized", r.work.triangles_rasterized},
                         {"fragments_written", r.work.fragments_written},
                         {"objects_at_level", r.work.objects_at_level}};
  if (r.foveation_check) {
    work["against_full_resolution"] = {{"frames", r.foveation_check->frames},
                                       {"inset_pixels", r.foveation_check->inset_pixels},
                                       {"inset_differing", r.foveation_check->inset_differing},
                                       {"periphery_psnr_db", r.foveation_check->periphery_psnr_db}};
  }
  j["work_per_stereo_frame"] = work;
  if (!r.tracker_latency.empty()) {
    nlohmann::json latency = nlohmann::json::array();
    for (const TrackerLatencyRow& row : r.tracker_latency) {
      nlohmann::json e = {{"source", row.source}};
      if (!row.failure.empty()) {
        e["failure"] = row.failure;
      } else {
        e["sample_to_latch"] = to_json(row.sample_to_latch);
        e["latch_to_present"] = to_json(row.latch_to_present);
        e["sample_to_present"] = to_json(row.sample_to_present);
        e["render_threads"] = row.render_threads;
        e["faults"] = row.faults;
      }
      latency.push_back(e);
    }
    j["tracker_latency"] = latency;
    j["refresh_hz"] = r.refresh_hz;
  }
  if (!r.video.empty()) {
    nlohmann::json video = nlohmann::json::array();
    for (const VideoTextureRow& row : r.video) video.push_back(video_json(row));
    j["video"] = video;
    j["refresh_hz"] = r.refresh_hz;
  }
  return j.dump(2) + "\n";
}

Status write_report_chart(const BenchReport& r, const std::string& path) {
  struct Bar {
    const Percentiles* ms = nullptr;  // nullptr: not measured (a short grey dash)
    uint8_t red = 0, green = 0, blue = 0;
  };
  std::vector<Bar> bars;
  for (const RendererRow& row : r.renderers) {
    // gazelight green, llvmpipe blue, softpipe red.
    const bool softpipe = row.name.find("softpipe") != std::string::npos;
    const Percentiles* ms = row.failure.empty() ? &row.ms : nullptr;
    if (row.is_gazelight) {
      bars.push_back({ms, 40, 160, 70});
    } else if (softpipe) {
      bars.push_back({ms, 200, 60, 50});
    } else {
      bars.push_back({ms, 50, 90, 200});
    }
  }
  // Tracker latency: sample → latch orange, latch → present purple, two bars per source.
  for (const TrackerLatencyRow& row : r.tracker_latency) {
    const bool ran = row.failure.empty();
    bars.push_back({ran ? &row.sample_to_latch : nullptr, 230, 140, 20});
    bars.push_back({ran ? &row.latch_to_present : nullptr, 130, 60, 170});
  }
  // Live video: the texture update of new frames teal, the frame age (every frame) grey.
  for (const VideoTextureRow& row : r.video) {
    const bool ran = row.failure.empty();
    bars.push_back({ran ? &row.update_new_frames : nullptr, 20, 150, 150});
    bars.push_back({ran ? &row.age_every_frame : nullptr, 110, 110, 110});
  }
  constexpr int kWidth = 640;
  constexpr int kBar = 24;
  constexpr int kGap = 12;
  constexpr int kLeft = 16;
  const int rows = static_cast<int>(bars.size());
  const int height = kGap + rows * (kBar + kGap);
  double longest = 0.0;
  for (const Bar& bar : bars) {
    if (bar.ms != nullptr) longest = std::max(longest, bar.ms->p99);
  }
  if (longest <= 0.0) longest = 1.0;
  const double pixels_per_ms = (kWidth - 2 * kLeft) / longest;
  std::vector<uint8_t> rgba(static_cast<size_t>(kWidth) * height * 4, 255);
  const auto fill = [&](int x0, int y0, int x1, int y1, uint8_t red, uint8_t green, uint8_t blue) {
    for (int y = std::max(0, y0); y < std::min(height, y1); ++y) {
      for (int x = std::max(0, x0); x < std::min(kWidth, x1); ++x) {
        uint8_t* p = &rgba[(static_cast<size_t>(y) * kWidth + x) * 4];
        p[0] = red, p[1] = green, p[2] = blue, p[3] = 255;
      }
    }
  };
  // Grid lines every millisecond (every 10 when the scale is long).
  const double step = longest > 40.0 ? 10.0 : 1.0;
  for (double ms = 0.0; ms <= longest; ms += step) {
    const int x = kLeft + static_cast<int>(ms * pixels_per_ms);
    fill(x, 0, x + 1, height, 220, 220, 220);
  }
  for (int i = 0; i < rows; ++i) {
    const Bar& bar = bars[static_cast<size_t>(i)];
    const int y = kGap + i * (kBar + kGap);
    if (bar.ms == nullptr) {
      fill(kLeft, y + kBar / 2 - 1, kLeft + 40, y + kBar / 2 + 1, 160, 160, 160);
      continue;
    }
    fill(kLeft, y, kLeft + std::max(1, static_cast<int>(bar.ms->p50 * pixels_per_ms)), y + kBar, bar.red,
         bar.green, bar.blue);
    const int p99 = kLeft + static_cast<int>(bar.ms->p99 * pixels_per_ms);
    fill(p99 - 1, y + kBar / 3, p99 + 1, y + kBar - kBar / 3, 0, 0, 0);
  }
  return platform::write_png(path, kWidth, height, rgba);
}

}  // namespace gazelight::apps
