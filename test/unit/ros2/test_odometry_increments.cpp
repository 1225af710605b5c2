#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "lost/ros2/odometry_increments.hpp"

using namespace lost;
using ros2::OdomVerdict;

namespace {
// A base's odometry at 50 Hz, limits of a TurtleBot-like base.
struct Base {
  ros2::OdometryIncrements odom{0.5, 1.5};
  double t = 100.0;
  OdomVerdict at(double x, double y, double theta, double dt = 0.02) {
    t += dt;
    return odom.add(t, core::Pose2{{x, y}, theta});
  }
};
}  // namespace

TEST(OdometryIncrements, StraightMotionIsForwardDistanceInTheBodysFrame) {
  Base b;
  EXPECT_EQ(b.at(1.0, 2.0, std::numbers::pi / 2), OdomVerdict::first);
  for (int i = 1; i <= 50; ++i) EXPECT_EQ(b.at(1.0, 2.0 + 0.005 * i, std::numbers::pi / 2), OdomVerdict::accepted);
  const ros2::Motion m = b.odom.take();
  EXPECT_NEAR(m.forward, 0.25, 1e-9);   // north, along the heading: forward whatever the odom frame
  EXPECT_NEAR(m.turn, 0.0, 1e-12);
  const ros2::Motion again = b.odom.take();
  EXPECT_EQ(again.forward, 0.0);
}

TEST(OdometryIncrements, BackwardsAndTurningAcrossPi) {
  Base b;
  b.at(0.0, 0.0, 3.1);
  b.at(-0.005 * std::cos(3.1) , -0.005 * std::sin(3.1), 3.1);   // reversing
  b.at(-0.005 * std::cos(3.1), -0.005 * std::sin(3.1), -3.1);   // +0.083 rad, across the wrap
  const ros2::Motion m = b.odom.take();
  EXPECT_NEAR(m.forward, -0.005, 1e-9);
  EXPECT_NEAR(m.turn, 2 * std::numbers::pi - 6.2, 1e-9);
}

TEST(OdometryIncrements, AResetIsAJumpThatAddsNothingAndBecomesTheReference) {
  Base b;
  b.at(10.0, 5.0, 1.0);
  b.at(10.0 + 0.005 * std::cos(1.0), 5.0 + 0.005 * std::sin(1.0), 1.0);
  b.odom.take();
  EXPECT_EQ(b.at(0.0, 0.0, 0.0), OdomVerdict::jump);   // the base's driver restarted at the origin
  EXPECT_EQ(b.odom.take().forward, 0.0);
  EXPECT_EQ(b.at(0.01, 0.0, 0.0), OdomVerdict::accepted);   // and motion goes on from the new origin
  EXPECT_NEAR(b.odom.take().forward, 0.01, 1e-12);
  EXPECT_EQ(b.odom.counters().jumps, 1u);
}

TEST(OdometryIncrements, ATurnFasterThanTheBaseCanTurnIsAJump) {
  Base b;
  b.at(0.0, 0.0, 0.0);
  EXPECT_EQ(b.at(0.0, 0.0, 1.0), OdomVerdict::jump);   // 1 rad in 20 ms
  EXPECT_EQ(b.odom.take().turn, 0.0);
}

TEST(OdometryIncrements, NonFinitePosesAndStampsAreDropped) {
  Base b;
  b.at(0.0, 0.0, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(b.at(nan, 0.0, 0.0), OdomVerdict::not_finite);
  EXPECT_EQ(b.at(0.0, 0.0, std::numeric_limits<double>::infinity()), OdomVerdict::not_finite);
  EXPECT_EQ(b.odom.add(nan, core::Pose2{{0.0, 0.0}, 0.0}), OdomVerdict::not_finite);
  // The reference is still the last good pose: the next one adds only its own motion.
  EXPECT_EQ(b.at(0.004, 0.0, 0.0), OdomVerdict::accepted);
  EXPECT_NEAR(b.odom.take().forward, 0.004, 1e-12);
  EXPECT_EQ(b.odom.counters().not_finite, 3u);
}

TEST(OdometryIncrements, StampsGoingBackwards) {
  Base b;
  b.at(0.0, 0.0, 0.0);
  b.at(0.005, 0.0, 0.0);
  EXPECT_EQ(b.at(0.5, 0.0, 0.0, -0.01), OdomVerdict::repeated);   // out of order: dropped
  EXPECT_EQ(b.at(0.5, 0.0, 0.0, 0.0), OdomVerdict::repeated);     // the same stamp again
  EXPECT_NEAR(b.odom.take().forward, 0.005, 1e-12);
  EXPECT_EQ(b.at(3.0, 3.0, 0.0, -50.0), OdomVerdict::backwards);   // the simulation restarted
  EXPECT_EQ(b.odom.take().forward, 0.0);
  EXPECT_EQ(b.at(3.01, 3.0, 0.0), OdomVerdict::accepted);
  EXPECT_NEAR(b.odom.take().forward, 0.01, 1e-12);
  EXPECT_EQ(b.odom.counters().backwards, 1u);
}

TEST(OdometryIncrements, AGapAllowsNoMoreThanASecondOfMotion) {
  Base b;
  b.at(0.0, 0.0, 0.0);
  EXPECT_EQ(b.at(0.4, 0.0, 0.0, 5.0), OdomVerdict::accepted);   // 0.4 m after a 5 s gap: possible
  EXPECT_EQ(b.at(5.0, 0.0, 0.0, 20.0), OdomVerdict::jump);      // 4.6 m: not in "a second" of motion
}
