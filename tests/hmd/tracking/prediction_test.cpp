// Pose prediction: exact on constant-rate motion, bounded with bird-quantised samples, clamped, and
// measured on the shipped head path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "gazelight/hmd/tracking/prediction.hpp"
#include "gazelight/hmd/tracking/trace.hpp"

namespace gazelight::hmd::tracking {
namespace {

constexpr double kRate = 100.0;  // Hz, about a bird's report rate

// Constant angular velocity ω (rad/s, tracker frame) from q0, constant linear velocity v from p0.
PoseSample constant_motion(double t, const glm::dvec3& omega, const glm::dquat& q0, const glm::dvec3& v) {
  PoseSample s;
  s.time_s = t;
  const double rate = glm::length(omega);
  s.orientation = rate > 0.0 ? glm::angleAxis(rate * t, omega / rate) * q0 : q0;
  s.position_m = glm::dvec3{0.1, 1.7, 2.0} + v * t;
  return s;
}

TEST(Prediction, ConstantYawIsPredictedExactly) {
  const glm::dvec3 yaw{0.0, -glm::radians(100.0), 0.0};  // 100°/s to the right
  PosePredictor predictor;
  for (int i = 0; i <= 10; ++i) predictor.add(constant_motion(i / kRate, yaw, glm::dquat{1, 0, 0, 0}, {}));
  for (const double ahead : {0.005, 0.020, 0.045}) {
    const double target = 10 / kRate + ahead;
    const auto predicted = predictor.predict(target);
    ASSERT_TRUE(predicted);
    const PoseSample truth = constant_motion(target, yaw, glm::dquat{1, 0, 0, 0}, {});
    // Stated tolerance: 1e-6° (the motion model is exact; only rounding remains).
    EXPECT_LT(angle_between_deg(predicted->orientation, truth.orientation), 1e-6) << "ahead " << ahead;
    EXPECT_NEAR(predicted->time_s, target, 1e-12);
  }
  EXPECT_NEAR(glm::length(predictor.angular_velocity()), glm::radians(100.0), 1e-9);
}

TEST(Prediction, TiltedAxisAndTranslationArePredictedExactly) {
  const glm::dvec3 omega{0.6, -1.4, 0.35};
  const glm::dquat q0 = glm::normalize(glm::dquat{0.9, 0.2, -0.3, 0.1});
  const glm::dvec3 v{0.3, -0.05, 0.8};
  PosePredictor predictor;
  for (int i = 0; i <= 20; ++i) predictor.add(constant_motion(i / kRate, omega, q0, v));
  const double target = 20 / kRate + 0.030;
  const auto predicted = predictor.predict(target);
  ASSERT_TRUE(predicted);
  const PoseSample truth = constant_motion(target, omega, q0, v);
  EXPECT_LT(angle_between_deg(predicted->orientation, truth.orientation), 1e-6);
  EXPECT_LT(glm::length(predicted->position_m - truth.position_m), 1e-9);
}

double quantise_angle(double degrees) {
  return std::round(degrees / 180.0 * 8192.0) * 180.0 / 8192.0;
}

TEST(Prediction, BirdQuantisedYawStaysWithinStatedTolerance) {
  // Reports quantised like the bird's 14-bit angles (0.022° steps). With an 8 ms minimum baseline
  // and a 20 ms interval, the error is at most half a step plus 2 · (step / 0.01 s) · 0.02 s ≈ 0.1°;
  // the stated tolerance is 0.1°.
  PosePredictor predictor;
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double t = i / kRate;
    const double truth_az = 100.0 * t - 90.0;
    PoseSample s;
    s.time_s = t;
    s.orientation = orientation_from_euler({quantise_angle(truth_az), quantise_angle(10.0), 0.0});
    predictor.add(s);
    if (i < 2) continue;
    const auto predicted = predictor.predict(t + 0.020);
    ASSERT_TRUE(predicted);
    const glm::dquat truth = orientation_from_euler({truth_az + 100.0 * 0.020, 10.0, 0.0});
    worst = std::max(worst, angle_between_deg(predicted->orientation, truth));
  }
  std::printf("quantised 100 deg/s yaw, 20 ms ahead: worst error %.4f deg\n", worst);
  EXPECT_LT(worst, 0.1);
}

TEST(Prediction, IntervalIsClamped) {
  const glm::dvec3 yaw{0.0, -glm::radians(100.0), 0.0};
  PosePredictor predictor;
  EXPECT_FALSE(predictor.predict(1.0));
  for (int i = 0; i <= 5; ++i)
    predictor.add(constant_motion(i / kRate, yaw, glm::dquat{1, 0, 0, 0}, {0.5, 0, 0}));
  const double newest = 5 / kRate;
  EXPECT_DOUBLE_EQ(predictor.clamped_interval(newest + 1.0), predictor.config().max_interval_s);
  EXPECT_DOUBLE_EQ(predictor.clamped_interval(newest - 1.0), 0.0);
  const auto far = predictor.predict(newest + 1.0);
  const auto at_clamp = predictor.predict(newest + predictor.config().max_interval_s);
  ASSERT_TRUE(far && at_clamp);
  EXPECT_LT(angle_between_deg(far->orientation, at_clamp->orientation), 1e-9);
  const auto past = predictor.predict(newest - 1.0);
  ASSERT_TRUE(past);
  EXPECT_LT(angle_between_deg(past->orientation, constant_motion(newest, yaw, {1, 0, 0, 0}, {}).orientation),
            1e-9);
}

TEST(Prediction, StaleReferenceMeansNoMotion) {
  PosePredictor predictor;
  PoseSample a;
  a.time_s = 0.0;
  PoseSample b = a;
  b.time_s = 0.5;  // half a second between reports: too old to estimate a velocity from
  b.orientation = orientation_from_euler({30.0, 0.0, 0.0});
  predictor.add(a);
  predictor.add(b);
  EXPECT_EQ(glm::length(predictor.angular_velocity()), 0.0);
  const auto predicted = predictor.predict(0.52);
  ASSERT_TRUE(predicted);
  EXPECT_LT(angle_between_deg(predicted->orientation, b.orientation), 1e-9);
}

struct ErrorStats {
  double rms = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

ErrorStats stats(std::vector<double> errors) {
  ErrorStats s;
  for (const double e : errors) s.rms += e * e;
  s.rms = std::sqrt(s.rms / static_cast<double>(errors.size()));
  std::sort(errors.begin(), errors.end());
  s.p99 = errors[static_cast<std::size_t>(0.99 * static_cast<double>(errors.size() - 1))];
  s.max = errors.back();
  return s;
}

TEST(Prediction, ReportsErrorOnTheShippedHeadPath) {
  const std::string path = std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/head-paths/office_lookaround.csv";
  auto trace = load_trace(path);
  ASSERT_TRUE(trace) << trace.error().message;
  for (const double ahead : {0.010, 0.020, 0.033}) {
    PosePredictor predictor;
    std::vector<double> predicted_errors;
    std::vector<double> held_errors;
    std::vector<double> position_errors_mm;
    for (const PoseSample& sample : trace->samples) {
      predictor.add(sample);
      const double target = sample.time_s + ahead;
      if (target > trace->end_time()) break;
      const PoseSample truth = trace->sample_at(target);
      const auto predicted = predictor.predict(target);
      ASSERT_TRUE(predicted);
      predicted_errors.push_back(angle_between_deg(predicted->orientation, truth.orientation));
      held_errors.push_back(angle_between_deg(sample.orientation, truth.orientation));
      position_errors_mm.push_back(glm::length(predicted->position_m - truth.position_m) * 1000.0);
    }
    const ErrorStats p = stats(predicted_errors);
    const ErrorStats h = stats(held_errors);
    const ErrorStats pos = stats(position_errors_mm);
    std::printf(
        "office_lookaround, %2.0f ms ahead: predicted rms %.4f p99 %.4f max %.4f deg | "
        "unpredicted rms %.4f p99 %.4f max %.4f deg | position rms %.3f max %.3f mm\n",
        ahead * 1000.0, p.rms, p.p99, p.max, h.rms, h.p99, h.max, pos.rms, pos.max);
    EXPECT_LT(p.rms, h.rms / 3.0) << "prediction should remove most of the latency error";
  }
}

}  // namespace
}  // namespace gazelight::hmd::tracking
