#include "gazelight/engine/frame_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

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

FrameReportLog::FrameReportLog(size_t capacity) : ring_(capacity == 0 ? 1 : capacity) {}

void FrameReportLog::add(const FrameReport& report) {
  ring_[next_] = report;
  next_ = (next_ + 1) % ring_.size();
  count_ = std::min(count_ + 1, ring_.size());
  ++added_;
}

const FrameReport& FrameReportLog::operator[](size_t i) const {
  const size_t oldest = (next_ + ring_.size() - count_) % ring_.size();
  return ring_[(oldest + i) % ring_.size()];
}

std::vector<FrameReport> FrameReportLog::ordered() const {
  std::vector<FrameReport> reports;
  reports.reserve(count_);
  for (size_t i = 0; i < count_; ++i) reports.push_back((*this)[i]);
  return reports;
}

std::string frame_report_summary(std::span<const FrameReport> frames) {
  using Field = double FrameReport::*;
  const std::pair<const char*, Field> stages[] = {
      {"pose", &FrameReport::pose_ms},
      {"scene", &FrameReport::scene_ms},
      {"controllers", &FrameReport::controllers_ms},
      {"lighting", &FrameReport::lighting_ms},
      {"raster", &FrameReport::raster_ms},
      {"present", &FrameReport::present_ms},
  };
  std::string text = "per-frame latency over " + std::to_string(frames.size()) + " presented frames (ms)\n";
  char line[160];
  std::snprintf(line, sizeof line, "%-17s %9s %9s %9s\n", "stage", "p50", "p99", "max");
  text += line;
  const auto row = [&](const char* name, const std::vector<double>& values) {
    const Percentiles p = percentiles(values);
    std::snprintf(line, sizeof line, "%-17s %9.3f %9.3f %9.3f\n", name, p.p50, p.p99, p.max);
    text += line;
  };
  std::vector<double> values(frames.size());
  for (const auto& [name, field] : stages) {
    for (size_t i = 0; i < frames.size(); ++i) values[i] = frames[i].*field;
    row(name, values);
  }
  for (size_t i = 0; i < frames.size(); ++i) values[i] = frames[i].total_ms();
  row("frame total", values);
  for (size_t i = 0; i < frames.size(); ++i) values[i] = frames[i].prediction_ms;
  row("prediction", values);
  for (size_t i = 0; i < frames.size(); ++i) values[i] = frames[i].motion_to_photon_ms;
  row("motion-to-photon", values);
  return text;
}

std::vector<uint32_t> histogram(std::span<const double> values, double max_ms, size_t bins) {
  std::vector<uint32_t> counts(bins, 0);
  if (bins == 0 || !(max_ms > 0.0)) return counts;
  for (const double v : values) {
    // NaN and negative values count as 0.
    const double scaled = (v > 0.0 ? v : 0.0) / max_ms * static_cast<double>(bins);
    const size_t bin = scaled >= static_cast<double>(bins - 1) ? bins - 1 : static_cast<size_t>(scaled);
    ++counts[bin];
  }
  return counts;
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
