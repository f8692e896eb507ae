// The complementary filter behind the Wrap-920 decoder: its start orientation from gravity and the
// magnetic field, convergence to a known static orientation, and the time-step clamp.
#include <gtest/gtest.h>

#include <cmath>

#include "gazelight/hmd/tracking/imu_complementary_filter.hpp"
#include "gazelight/hmd/tracking/pose.hpp"

namespace {

using gazelight::hmd::tracking::angle_between_deg;
using gazelight::hmd::tracking::ImuComplementaryFilter;
using gazelight::hmd::tracking::ImuFilterGains;
using gazelight::hmd::tracking::ImuReading;
using gazelight::hmd::tracking::orientation_from_euler;
using gazelight::hmd::tracking::orientation_from_gravity_and_field;

ImuReading static_reading(const glm::dquat& orientation) {
  const glm::dquat body_from_world = glm::conjugate(orientation);
  ImuReading reading;
  reading.accel = body_from_world * glm::dvec3(0.0, 9.81, 0.0);
  reading.mag = body_from_world * glm::dvec3(0.0, -40.0, -20.0);  // µT, dipping towards north (−z)
  return reading;
}

TEST(ImuFilter, GravityAndNorthGiveTheOrientation) {
  const auto identity = orientation_from_gravity_and_field({0.0, 1.0, 0.0}, {0.0, -0.5, -0.8});
  ASSERT_TRUE(identity);
  EXPECT_LT(angle_between_deg(*identity, glm::dquat(1.0, 0.0, 0.0, 0.0)), 1e-9);
  const glm::dquat truth = orientation_from_euler({-120.0, 40.0, -25.0});
  const ImuReading reading = static_reading(truth);
  const auto found = orientation_from_gravity_and_field(reading.accel, reading.mag);
  ASSERT_TRUE(found);
  EXPECT_LT(angle_between_deg(*found, truth), 1e-9);
}

TEST(ImuFilter, DegenerateVectorsGiveNoOrientation) {
  EXPECT_FALSE(orientation_from_gravity_and_field({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}));
  EXPECT_FALSE(orientation_from_gravity_and_field({0.0, 1.0, 0.0}, {0.0, 0.0, 0.0}));
  EXPECT_FALSE(orientation_from_gravity_and_field({0.0, 1.0, 0.0}, {0.0, -3.0, 0.0}));  // field vertical
}

TEST(ImuFilter, ConvergesToAStaticOrientationFromAWrongStart) {
  const glm::dquat truth = orientation_from_euler({50.0, -15.0, 5.0});
  ImuComplementaryFilter filter(ImuFilterGains{2.0, 1.0, 0.05});
  (void)filter.update(static_reading(truth), 0.0);
  filter.set_orientation(orientation_from_euler({10.0, 20.0, -30.0}));  // ≈ 60° off
  const double start_error = angle_between_deg(filter.orientation(), truth);
  ASSERT_GT(start_error, 40.0);
  double error_after_1s = 0.0;
  for (int i = 1; i <= 800; ++i) {  // 8 s at 100 Hz
    (void)filter.update(static_reading(truth), i * 0.01);
    if (i == 100) error_after_1s = angle_between_deg(filter.orientation(), truth);
  }
  EXPECT_LT(error_after_1s, start_error * 0.6);
  EXPECT_LT(angle_between_deg(filter.orientation(), truth), 0.05);
}

TEST(ImuFilter, GyroBiasLeavesABoundedError) {
  // A constant 1 °/s gyro bias: uncorrected it would drift 10° in 10 s; the filter holds the
  // error near bias / gain (≈ 0.5–1°).
  const glm::dquat truth = orientation_from_euler({0.0, 0.0, 0.0});
  ImuComplementaryFilter filter;
  for (int i = 0; i <= 1000; ++i) {
    ImuReading reading = static_reading(truth);
    reading.gyro_rad_s = glm::dvec3(glm::radians(1.0), glm::radians(1.0), 0.0);
    (void)filter.update(reading, i * 0.01);
  }
  EXPECT_LT(angle_between_deg(filter.orientation(), truth), 1.5);
}

TEST(ImuFilter, LongGapsAreClampedToTheMaximumStep) {
  ImuComplementaryFilter filter(ImuFilterGains{0.0, 0.0, 0.05});
  ImuReading reading = static_reading(glm::dquat(1.0, 0.0, 0.0, 0.0));
  (void)filter.update(reading, 0.0);
  reading.gyro_rad_s = glm::dvec3(0.0, glm::radians(100.0), 0.0);
  (void)filter.update(reading, 10.0);  // a 10 s gap integrates only 50 ms: 5°
  EXPECT_NEAR(angle_between_deg(filter.orientation(), glm::dquat(1.0, 0.0, 0.0, 0.0)), 5.0, 1e-9);
}

TEST(ImuFilter, ResetStartsAgainFromTheNextReading) {
  ImuComplementaryFilter filter;
  (void)filter.update(static_reading(orientation_from_euler({90.0, 0.0, 0.0})), 0.0);
  filter.reset();
  EXPECT_FALSE(filter.initialised());
  const glm::dquat truth = orientation_from_euler({-30.0, 10.0, 0.0});
  (void)filter.update(static_reading(truth), 5.0);
  EXPECT_LT(angle_between_deg(filter.orientation(), truth), 1e-9);
}

}  // namespace
