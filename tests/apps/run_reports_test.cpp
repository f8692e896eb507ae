// Frame reports (engine/frame_stats.hpp) and mouse-look (hmd/tracking/mouse_look.hpp), the pieces of
// `gazelight run` that need no scene.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "gazelight/engine/frame_stats.hpp"
#include "gazelight/hmd/tracking/mouse_look.hpp"
#include "run_latency_chart.hpp"

namespace gazelight::apps::test {
namespace {

engine::FrameReport report_with_mtp(double ms) {
  engine::FrameReport report;
  report.motion_to_photon_ms = ms;
  report.raster_ms = ms / 2;
  return report;
}

TEST(FrameReportLog, KeepsTheNewestReportsOldestFirst) {
  engine::FrameReportLog log(3);
  for (int i = 0; i < 5; ++i) log.add(report_with_mtp(i));
  EXPECT_EQ(log.size(), 3u);
  EXPECT_EQ(log.total_added(), 5u);
  EXPECT_EQ(log[0].motion_to_photon_ms, 2.0);
  EXPECT_EQ(log[2].motion_to_photon_ms, 4.0);
  const std::vector<engine::FrameReport> ordered = log.ordered();
  ASSERT_EQ(ordered.size(), 3u);
  EXPECT_EQ(ordered[1].motion_to_photon_ms, 3.0);
}

TEST(FrameReportSummary, GivesPercentilesOfEveryStage) {
  std::vector<engine::FrameReport> frames;
  for (int i = 1; i <= 100; ++i) frames.push_back(report_with_mtp(i));
  const std::string summary = engine::frame_report_summary(frames);
  EXPECT_NE(summary.find("over 100 presented frames"), std::string::npos) << summary;
  // Nearest rank: p50 = 50, p99 = 99, max = 100.
  EXPECT_NE(summary.find("motion-to-photon     50.000    99.000   100.000"), std::string::npos) << summary;
  EXPECT_NE(summary.find("raster               25.000    49.500    50.000"), std::string::npos) << summary;
}

TEST(FrameReportHistogram, BinsValuesAndClampsOutliersAndNaN) {
  const std::vector<double> values{0.0, 0.5, 1.5, 3.9, 100.0, -1.0, std::numeric_limits<double>::quiet_NaN()};
  const std::vector<uint32_t> counts = engine::histogram(values, 4.0, 4);
  ASSERT_EQ(counts.size(), 4u);
  EXPECT_EQ(counts[0], 4u);  // 0, 0.5, −1 and NaN count as 0
  EXPECT_EQ(counts[1], 1u);
  EXPECT_EQ(counts[2], 0u);
  EXPECT_EQ(counts[3], 2u);  // 3.9 and the outlier
}

TEST(LatencyChart, DrawsBarsOnAFixedSizeImage) {
  std::vector<engine::FrameReport> frames;
  for (int i = 1; i <= 50; ++i) frames.push_back(report_with_mtp(10.0 + i * 0.1));
  const LatencyChart chart = draw_latency_chart(frames);
  ASSERT_GT(chart.width, 0);
  ASSERT_EQ(chart.rgba.size(), static_cast<size_t>(chart.width) * chart.height * 4);
  // Something besides the background was drawn (bars and text).
  size_t bright = 0;
  for (size_t i = 0; i < chart.rgba.size(); i += 4) bright += chart.rgba[i] > 80 || chart.rgba[i + 2] > 80;
  EXPECT_GT(bright, 2000u);
  // An empty run still draws (no division by zero, no crash).
  EXPECT_EQ(draw_latency_chart({}).rgba.size(), chart.rgba.size());
}

class ScriptedPointer final : public hmd::tracking::PointerInput {
 public:
  hmd::tracking::PointerMotion take_motion() override {
    const hmd::tracking::PointerMotion m = motion;
    motion = {};
    return m;
  }
  hmd::tracking::PointerMotion motion;
};

TEST(MouseLook, DraggingRightTurnsRightAndDraggingDownLooksDown) {
  ScriptedPointer pointer;
  hmd::tracking::MouseLookConfig config;
  config.degrees_per_pixel = 0.5;
  config.start = {10.0, 0.0, 0.0};
  config.min_sample_interval_s = 0.0;
  hmd::tracking::MouseLookTracker tracker(pointer, config);
  pointer.motion = {40.0, 20.0};
  hmd::tracking::PoseSample sample;
  ASSERT_EQ(tracker.next(sample, std::chrono::milliseconds(0)), hmd::tracking::NextResult::sample);
  const hmd::tracking::EulerDegrees angles = hmd::tracking::euler_from_orientation(sample.orientation);
  EXPECT_NEAR(angles.azimuth, 30.0, 1e-9);
  EXPECT_NEAR(angles.elevation, -10.0, 1e-9);
  EXPECT_NEAR(angles.roll, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(tracker.latest(0)->time_s, sample.time_s);
  EXPECT_FALSE(tracker.latest(1).has_value());
}

TEST(MouseLook, ElevationIsClampedAndSamplesAreRateLimited) {
  ScriptedPointer pointer;
  hmd::tracking::MouseLookConfig config;
  config.min_sample_interval_s = 3600.0;  // only the first next() produces a sample
  hmd::tracking::MouseLookTracker tracker(pointer, config);
  pointer.motion = {0.0, -100000.0};  // far up
  hmd::tracking::PoseSample sample;
  ASSERT_EQ(tracker.next(sample, std::chrono::milliseconds(0)), hmd::tracking::NextResult::sample);
  EXPECT_DOUBLE_EQ(tracker.angles().elevation, config.max_elevation_deg);
  EXPECT_EQ(tracker.next(sample, std::chrono::milliseconds(0)), hmd::tracking::NextResult::timeout);
  EXPECT_EQ(tracker.counters().samples, 1u);
}

}  // namespace
}  // namespace gazelight::apps::test
