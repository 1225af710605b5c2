#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "lost/core/sight.hpp"

using namespace lost::core;

namespace {
// A 180-degree scan of 181 beams, a degree apart, each `far` metres except
// the beams within `half_width_deg` of `wall_bearing_deg`, which return at `wall_m`.
struct Scan {
  std::vector<float> ranges;
  ScanView view;
  explicit Scan(float far, double wall_bearing_deg = 0.0, double half_width_deg = -1.0, float wall_m = 0.0f)
      : ranges(181, far) {
    for (int i = 0; i < 181; ++i)
      if (std::abs(i - 90 - wall_bearing_deg) <= half_width_deg) ranges[i] = wall_m;
    view = ScanView{-std::numbers::pi / 2, deg_to_rad(1.0), 8.0, ranges};
  }
};
const Pose2 origin{{0.0, 0.0}, 0.0};
}  // namespace

TEST(LineOfSight, HidesWhatLiesBeyondAReturnAndClearsWhatLiesBeforeIt) {
  const Scan scan(8.0f, 0.0, 10.0, 1.0f);   // a wall 1 m ahead, 20 degrees wide
  const LineOfSight sight(scan.view, origin, 0.3);
  EXPECT_FALSE(sight.clear_to({2.0, 0.0}));
  EXPECT_TRUE(sight.clear_to({0.8, 0.0}));
  EXPECT_TRUE(sight.clear_to({1.25, 0.0})) << "within the tolerance of the return: at the wall, not beyond it";
  EXPECT_TRUE(sight.clear_to({2.0, 1.5})) << "beside the wall";
}

TEST(LineOfSight, JudgesOnlyWhatTheLaserCoversAndFollowsTheRobotsPose) {
  const Scan scan(0.5f);   // walls all round, half a metre off
  const LineOfSight sight(scan.view, origin, 0.3);
  EXPECT_FALSE(sight.clear_to({2.0, 0.0}));
  EXPECT_TRUE(sight.clear_to({-2.0, 0.1})) << "behind the robot: no beam, no judgement";
  const LineOfSight turned(scan.view, Pose2{{1.0, 1.0}, std::numbers::pi}, 0.3);
  EXPECT_TRUE(turned.clear_to({3.0, 1.0})) << "behind it, now it faces -x";
  EXPECT_FALSE(turned.clear_to({-1.0, 1.0}));
}

TEST(LineOfSight, NoReturnMeansClearAndNoScanJudgesNothing) {
  std::vector<float> ranges(181, std::numeric_limits<float>::infinity());
  ranges[90] = std::numeric_limits<float>::quiet_NaN();
  const ScanView view{-std::numbers::pi / 2, deg_to_rad(1.0), 8.0, ranges};
  EXPECT_TRUE(LineOfSight(view, origin, 0.3).clear_to({5.0, 0.0}));
  EXPECT_TRUE(LineOfSight(view, origin, 0.3).clear_to({5.0, 1.0}));
  EXPECT_TRUE(LineOfSight(ScanView{}, origin, 0.3).clear_to({5.0, 0.0}));
}

TEST(LineOfSight, SeesPastAPointOnlyWhenTheBeamGoesBeyondItByTheMargin) {
  const Scan scan(8.0f, 0.0, 10.0, 2.0f);   // a wall 2 m ahead, 20 degrees wide
  const LineOfSight sight(scan.view, origin, 0.3);
  EXPECT_EQ(sight.sees_past({1.5, 0.0}, 0.3), std::optional<bool>(true));
  EXPECT_EQ(sight.sees_past({1.8, 0.0}, 0.3), std::optional<bool>(false)) << "clear to it, but the wall is too near behind";
  EXPECT_TRUE(sight.clear_to({1.8, 0.0}));
  EXPECT_EQ(sight.sees_past({3.0, 0.0}, 0.3), std::optional<bool>(false));
  EXPECT_EQ(sight.sees_past({-2.0, 0.1}, 0.3), std::nullopt) << "behind the robot: not judged";
  EXPECT_EQ(sight.sees_past({0.1, 0.0}, 0.3), std::nullopt) << "at the robot: not judged";
  EXPECT_EQ(LineOfSight(ScanView{}, origin, 0.3).sees_past({2.0, 0.0}, 0.3), std::nullopt);
  std::vector<float> none(181, std::numeric_limits<float>::infinity());
  const ScanView open{-std::numbers::pi / 2, deg_to_rad(1.0), 8.0, none};
  EXPECT_EQ(LineOfSight(open, origin, 0.3).sees_past({5.0, 1.0}, 0.3), std::optional<bool>(true)) << "no return: open";
}
