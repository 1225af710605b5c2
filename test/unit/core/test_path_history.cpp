#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lost/core/path_history.hpp"

using namespace lost::core;

namespace {
// A robot that drives due east at 0.25 m/s while its odometric heading gains
// `rate` rad/s and nothing is taken out: the recorded path curls away from the
// true straight line, as a drifting odometry's does.
struct DriftingDrive {
  PathHistory path{4.0, 1000};
  Vec2 position{0.0, 0.0};
  double heading = 0.0;
  double t = 0.0;

  void run(double seconds, double rate) {
    for (int i = 0; i < static_cast<int>(seconds * 10); ++i) {
      path.record(t, position, 0.0);
      position += 0.025 * Vec2{std::cos(heading + 0.5 * rate * 0.1), std::sin(heading + 0.5 * rate * 0.1)};
      heading += rate * 0.1;
      t += 0.1;
    }
  }
};
}  // namespace

TEST(PathHistory, SummingAgainWithoutTheDriftStraightensThePath) {
  DriftingDrive drive;
  const double rate = deg_to_rad(2.0) / 60.0;
  drive.run(400.0, rate);
  ASSERT_GT(std::abs(drive.position.y()), 10.0);   // 100 m curled by 13 degrees
  const Vec2 now = drive.path.recalibrate(rate, 0.0, drive.t, drive.position);
  EXPECT_NEAR(now.x(), 100.0, 0.05);
  EXPECT_NEAR(now.y(), 0.0, 0.3);                   // keyframes 4 s apart: 1 m of path each
  // A point on the path moved with it: the keyframe at 200 s lies at x = 50 again.
  const auto shift = drive.path.shift_at(200.0);
  ASSERT_TRUE(shift.has_value());
  EXPECT_GT(shift->norm(), 2.0);
  EXPECT_EQ(*drive.path.shift_at(drive.t), now - drive.position);
}

TEST(PathHistory, TheRightRateLeavesACorrectedPathAlone) {
  // Recalibrating twice with the same rate: the second time nothing moves.
  DriftingDrive drive;
  const double rate = deg_to_rad(-1.0) / 60.0;
  drive.run(200.0, rate);
  const Vec2 once = drive.path.recalibrate(rate, 0.0, drive.t, drive.position);
  const Vec2 twice = drive.path.recalibrate(rate, 0.0, drive.t, once);
  EXPECT_NEAR((twice - once).norm(), 0.0, 1e-9);
  EXPECT_NEAR(drive.path.shift_at(100.0)->norm(), 0.0, 1e-9);
}

TEST(PathHistory, KeepsABoundedHistory) {
  PathHistory path(1.0, 10);
  for (int i = 0; i < 100; ++i) path.record(0.5 * i, Vec2{0.5 * i, 0.0}, 0.0);
  EXPECT_EQ(path.size(), 10u);
  path.recalibrate(0.0, 0.0, 50.0, Vec2{50.0, 0.0});
  EXPECT_FALSE(path.shift_at(10.0).has_value()) << "older than the history";
  EXPECT_TRUE(path.shift_at(45.0).has_value());
}

TEST(PathHistory, ResummedAtAnswersWithoutMovingAnything) {
  // The positions a rate would give, at chosen times, are those recalibrate()
  // then moves the keyframes to; asking first changes nothing.
  DriftingDrive drive;
  const double rate = deg_to_rad(3.0) / 60.0;
  drive.run(200.0, rate);
  const std::vector<double> times{0.0, 100.0, 196.0};
  const auto asked = drive.path.resummed_at(rate, 0.0, times);
  const auto again = drive.path.resummed_at(rate, 0.0, times);
  EXPECT_EQ(asked, again);
  EXPECT_GT(asked[1].x(), 23.5);   // the keyframe before 100 s of 0.25 m/s due east, straightened
  EXPECT_NEAR(asked[1].y(), 0.0, 0.05);
  drive.path.recalibrate(rate, 0.0, drive.t, drive.position);
  const auto after = drive.path.resummed_at(rate, 0.0, times);
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_NEAR((after[i] - asked[i]).norm(), 0.0, 1e-9);
}
