#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "lost/core/drift.hpp"
#include "lost/core/units.hpp"

using namespace lost::core;

namespace {
// A robot drives laps of a 10 m square at 0.25 m/s while its odometric heading
// gains `rate` rad/s; the path records what the odometry said, a keyframe a second.
struct DriftingLaps {
  PathHistory path{1.0, 100000};
  std::vector<Visit> visits;
  double t = 0.0;
  DriftingLaps(double rate, int laps) {
    Vec2 at{0.0, 0.0};
    double heading = 0.0;   // true heading
    path.record(t, at, 0.0);
    visits.push_back(Visit{0, t});
    for (int lap = 0; lap < laps; ++lap) {
      for (int side = 0; side < 4; ++side) {
        for (int s = 0; s < 40; ++s) {   // 10 m at 0.25 m/s
          t += 1.0;
          const double believed = heading + rate * t;
          at += 0.25 * Vec2{std::cos(believed), std::sin(believed)};
          path.record(t, at, 0.0);
        }
        heading += std::numbers::pi / 2;
      }
      path.record(t, at, 0.0, true);
      visits.push_back(Visit{0, t});   // back at the start: Event 0 again
    }
  }
};
}  // namespace

TEST(FitLoopDrift, FindsTheRateThatClosesTheLoops) {
  const double rate = deg_to_rad(2.0) / 60.0;
  DriftingLaps laps(rate, 3);
  const auto fit = fit_loop_drift(laps.path, 0.0, laps.visits, LoopFit{deg_to_rad(20.0) / 60.0, 8.0, 0.0, false});
  ASSERT_TRUE(fit);
  EXPECT_NEAR(rad_to_deg(*fit) * 60.0, 2.0, 0.05);
}

TEST(FitLoopDrift, NothingWithoutALongEnoughLoop) {
  DriftingLaps laps(0.001, 1);
  EXPECT_FALSE(fit_loop_drift(laps.path, 0.0, std::span(laps.visits).first(1), LoopFit{0.01, 8.0, 0.0, false}));
  EXPECT_FALSE(fit_loop_drift(laps.path, 0.0, laps.visits, LoopFit{0.01, 1000.0, 0.0, false}));   // the lap took 160 s
}

TEST(FitLoopDrift, NoEstimateBeyondThePlausibleRate) {
  DriftingLaps laps(deg_to_rad(10.0) / 60.0, 2);
  EXPECT_FALSE(fit_loop_drift(laps.path, 0.0, laps.visits, LoopFit{deg_to_rad(2.0) / 60.0, 8.0, 0.0, false}));
}

TEST(FitTeamDrift, TurnsTheWayBetweenTwoPlacesOntoTheTeamsBearing) {
  // One straight leg of 100 s; the team says the leg runs along +x.
  const double rate = deg_to_rad(3.0) / 60.0;
  PathHistory path{1.0, 1000};
  Vec2 at{0.0, 0.0};
  path.record(0.0, at, 0.0);
  for (int s = 1; s <= 100; ++s) {
    at += 0.25 * Vec2{std::cos(rate * s), std::sin(rate * s)};
    path.record(s, at, 0.0);
  }
  const auto fit = fit_team_drift(path, 0.0, 0.0, 100.0, 0.0, deg_to_rad(20.0) / 60.0);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(rad_to_deg(*fit) * 60.0, 3.0, 0.1);
  EXPECT_FALSE(fit_team_drift(path, 0.0, 0.0, 100.0, 2.5, deg_to_rad(20.0) / 60.0));   // no plausible rate turns it that far
}
