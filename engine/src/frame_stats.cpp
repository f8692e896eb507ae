#include "gazelight/engine/frame_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gazelight::engine {

Percentiles percentiles(std::vector<double> values) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  auto rank = [&](double p) {
    const auto index = static_cast<size_t>(std::ceil(p * static_cast<double>(values.size()))) - 1;
    return values[std::min(index, values.size() - 1)];
  };
  return {rank(0.50), rank(0.99), values.back()};
}

std::string latency_summary(std::span<const FrameTimings> frames) {
  std::vector<double> controllers, lighting, raster, total;
  for (const FrameTimings& f : frames) {
    controllers.push_back(f.controllers_ms);
    lighting.push_back(f.lighting_ms);
    raster.push_back(f.raster_ms);
    total.push_back(f.total_ms());
  }
  std::string text = "per-frame latency over " + std::to_string(frames.size()) + " frames (ms)\n";
  char line[160];
  std::snprintf(line, sizeof line, "%-12s %9s %9s %9s\n", "stage", "p50", "p99", "max");
  text += line;
  const std::pair<const char*, std::vector<double>*> rows[] = {
      {"controllers", &controllers}, {"lighting", &lighting}, {"raster", &raster}, {"total", &total}};
  for (const auto& [name, values] : rows) {
    const Percentiles p = percentiles(*values);
    std::snprintf(line, sizeof line, "%-12s %9.3f %9.3f %9.3f\n", name, p.p50, p.p99, p.max);
    text += line;
  }
  return text;
}

std::vector<uint8_t> displayed_rgba(const raster::ColorBuffer& buffer) {
  std::vector<uint8_t> rgba(static_cast<size_t>(buffer.width()) * static_cast<size_t>(buffer.height()) * 4);
  size_t i = 0;
  for (int y = 0; y < buffer.height(); ++y) {
    for (int x = 0; x < buffer.width(); ++x) {
      const raster::Rgba8 c = buffer.pixel(x, y);
      rgba[i++] = c.r, rgba[i++] = c.g, rgba[i++] = c.b, rgba[i++] = 255;
    }
  }
  return rgba;
}

}  // namespace gazelight::engine
