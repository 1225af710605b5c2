#include <gtest/gtest.h>

#include <numbers>

#include "lost/core/odometry.hpp"

using namespace lost::core;

TEST(Odometry, StraightLine) {
  Odometry odo(0.33);
  for (int i = 0; i < 100; ++i) odo.integrate({0.01, 0.01});
  EXPECT_NEAR(odo.pose().position.x(), 1.0, 1e-12);
  EXPECT_NEAR(odo.pose().position.y(), 0.0, 1e-12);
  EXPECT_NEAR(odo.odometer(), 1.0, 1e-12);
}

TEST(Odometry, TurnInPlaceMovesNothing) {
  Odometry odo(0.33);
  const auto inc = wheel_increment_for(0.0, std::numbers::pi / 200.0, 0.33);
  for (int i = 0; i < 100; ++i) odo.integrate(inc);
  EXPECT_NEAR(odo.pose().theta, std::numbers::pi / 2.0, 1e-12);
  EXPECT_NEAR(odo.pose().position.norm(), 0.0, 1e-12);
}

TEST(Odometry, FullCircleReturnsToStart) {
  Odometry odo(0.4);
  const double radius = 2.0, steps = 2000.0;
  const double ds = 2.0 * std::numbers::pi * radius / steps;
  const auto inc = wheel_increment_for(ds, ds / radius, 0.4);
  for (int i = 0; i < 2000; ++i) odo.integrate(inc);
  EXPECT_NEAR(odo.pose().position.norm(), 0.0, 1e-9);
  EXPECT_NEAR(wrap_angle(odo.pose().theta), 0.0, 1e-9);
  EXPECT_NEAR(odo.odometer(), 2.0 * std::numbers::pi * radius, 1e-9);
}

TEST(Odometry, UnequalWheelsDrift) {
  // A 1% larger right wheel bends a "straight" run to the left: the frame drifts.
  Odometry odo(0.33);
  for (int i = 0; i < 1000; ++i) odo.integrate({0.01, 0.0101});
  EXPECT_GT(odo.pose().theta, 0.25);
  EXPECT_GT(odo.pose().position.y(), 1.0);
}
