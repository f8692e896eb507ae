// Head-angle conventions of the tracker frame, and the sample hand-off channel.
#include <gtest/gtest.h>

#include <thread>

#include "gazelight/hmd/tracking/pose.hpp"
#include "gazelight/hmd/tracking/sample_channel.hpp"

namespace gazelight::hmd::tracking {
namespace {

glm::dvec3 forward(const glm::dquat& q) {
  return q * glm::dvec3{0.0, 0.0, -1.0};
}

TEST(Pose, EulerConventions) {
  EXPECT_NEAR(forward(orientation_from_euler({90.0, 0.0, 0.0})).x, 1.0, 1e-12);    // right
  EXPECT_NEAR(forward(orientation_from_euler({-90.0, 0.0, 0.0})).x, -1.0, 1e-12);  // left
  EXPECT_NEAR(forward(orientation_from_euler({0.0, 90.0, 0.0})).y, 1.0, 1e-12);    // up
  const glm::dvec3 right = orientation_from_euler({0.0, 0.0, 30.0}) * glm::dvec3{1.0, 0.0, 0.0};
  EXPECT_NEAR(right.y, -0.5, 1e-12);  // right ear down
}

TEST(Pose, EulerRoundTrip) {
  for (double az = -170.0; az <= 180.0; az += 35.0) {
    for (double el = -80.0; el <= 80.0; el += 20.0) {
      for (double roll = -150.0; roll <= 150.0; roll += 50.0) {
        const EulerDegrees e = euler_from_orientation(orientation_from_euler({az, el, roll}));
        EXPECT_NEAR(e.azimuth, az, 1e-9);
        EXPECT_NEAR(e.elevation, el, 1e-9);
        EXPECT_NEAR(e.roll, roll, 1e-9);
      }
    }
  }
}

TEST(Pose, StraightUpKeepsTheHeading) {
  const glm::dquat q = orientation_from_euler({40.0, 90.0, 0.0});
  const EulerDegrees e = euler_from_orientation(q);
  EXPECT_NEAR(e.elevation, 90.0, 1e-6);
  EXPECT_LT(angle_between_deg(orientation_from_euler(e), q), 1e-4);
}

TEST(SampleChannel, DeliversInOrderAndDropsOldestWhenFull) {
  SampleChannel channel(4);
  for (int i = 0; i < 6; ++i) {
    PoseSample s;
    s.time_s = i;
    channel.publish(s);
  }
  EXPECT_EQ(channel.dropped(), 2u);
  PoseSample out;
  for (int i = 2; i < 6; ++i) {
    ASSERT_EQ(channel.wait_next(out, std::chrono::milliseconds(0)), NextResult::sample);
    EXPECT_EQ(out.time_s, i);
  }
  EXPECT_EQ(channel.wait_next(out, std::chrono::milliseconds(1)), NextResult::timeout);
  ASSERT_TRUE(channel.latest(0));
  EXPECT_EQ(channel.latest(0)->time_s, 5);
  EXPECT_FALSE(channel.latest(1));
}

TEST(SampleChannel, CloseWakesAWaiter) {
  SampleChannel channel;
  NextResult result = NextResult::sample;
  std::thread waiter([&] {
    PoseSample out;
    result = channel.wait_next(out, std::chrono::seconds(30));
  });
  channel.close();
  waiter.join();
  EXPECT_EQ(result, NextResult::ended);
}

}  // namespace
}  // namespace gazelight::hmd::tracking
