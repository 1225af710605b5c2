#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "lost/core/compass.hpp"
#include "lost/core/units.hpp"

namespace {

using lost::core::CompassParams;
using lost::core::deg_to_rad;
using lost::core::ScanView;
using lost::core::Vec2;
using lost::core::WallCompass;

// A room of straight walls around a laser at the origin, turned by `turn` in
// the laser's frame, scanned over 180 degrees at two beams a degree.
struct Room {
  std::vector<std::pair<Vec2, Vec2>> walls;
  double range_max = 8.0;
  std::vector<float> ranges;

  // A corridor 2 m wide along the x axis with a cross wall 5 m ahead, all turned by `turn`.
  static Room corridor(double turn) {
    Room r;
    const double c = std::cos(turn), s = std::sin(turn);
    auto rot = [&](Vec2 v) { return Vec2{c * v.x() - s * v.y(), s * v.x() + c * v.y()}; };
    auto add = [&](Vec2 a, Vec2 b) { r.walls.emplace_back(rot(a), rot(b)); };
    add({-5.0, 1.0}, {5.0, 1.0});
    add({-5.0, -1.0}, {5.0, -1.0});
    add({5.0, -1.0}, {5.0, 1.0});
    return r;
  }

  // A round hall of radius 4 m about the laser, as a polygon of 720 sides.
  static Room round_hall() {
    Room r;
    constexpr int kSides = 720;
    for (int k = 0; k < kSides; ++k) {
      const double a = 2 * std::numbers::pi * k / kSides, b = 2 * std::numbers::pi * (k + 1) / kSides;
      r.walls.emplace_back(Vec2{4.0 * std::cos(a), 4.0 * std::sin(a)}, Vec2{4.0 * std::cos(b), 4.0 * std::sin(b)});
    }
    return r;
  }

  ScanView scan(double noise_m = 0.0, unsigned seed = 1) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    ranges.assign(361, static_cast<float>(range_max));
    for (std::size_t i = 0; i < ranges.size(); ++i) {
      const double a = -std::numbers::pi / 2 + deg_to_rad(0.5) * static_cast<double>(i);
      const Vec2 d{std::cos(a), std::sin(a)};
      double best = range_max;
      for (const auto& [p, q] : walls) {
        const Vec2 e = q - p;
        const double den = d.x() * e.y() - d.y() * e.x();
        if (std::abs(den) < 1e-12) continue;
        const double t = (p.x() * e.y() - p.y() * e.x()) / den;        // along the beam
        const double s = (p.x() * d.y() - p.y() * d.x()) / den;        // along the wall
        if (t > 0.0 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
      }
      if (best < range_max) best += noise_m * n(rng);
      ranges[i] = static_cast<float>(best);
    }
    return ScanView{-std::numbers::pi / 2, deg_to_rad(0.5), range_max, ranges};
  }
};

CompassParams every_step() {
  CompassParams p;
  p.enabled = true;
  p.period_s = 0.0;
  p.gain = 1.0;
  return p;
}

TEST(WallCompass, CutsAScanIntoStraightPiecesAlongTheWalls) {
  Room room = Room::corridor(deg_to_rad(20.0));
  WallCompass compass(every_step());
  std::vector<WallCompass::Piece> pieces;
  compass.pieces_of(room.scan(0.01), pieces);
  ASSERT_GE(pieces.size(), 10u);
  for (const auto& piece : pieces) {
    // Every piece runs along the corridor (20 deg) or across it (110 deg), within a degree or two.
    const double off = std::remainder(piece.angle - deg_to_rad(20.0), std::numbers::pi / 2);
    EXPECT_LT(std::abs(off), deg_to_rad(2.5)) << piece.angle;
    EXPECT_GE(piece.length, 0.5);
  }
}

TEST(WallCompass, TurnsAHeadingThatHasErredBackOntoTheWalls) {
  Room room = Room::corridor(0.0);
  WallCompass compass(every_step());
  EXPECT_FALSE(compass.fix(room.scan(0.01, 1), 0.3, 0.0));   // notes the direction: no fix yet
  ASSERT_TRUE(compass.direction());
  EXPECT_NEAR(*compass.direction(), 0.3, deg_to_rad(0.5));
  // The body has not turned, but the odometry now says 3 degrees more.
  const auto fix = compass.fix(room.scan(0.01, 2), 0.3 + deg_to_rad(3.0), 1.0);
  ASSERT_TRUE(fix);
  EXPECT_NEAR(*fix, -deg_to_rad(3.0), deg_to_rad(0.5));
}

TEST(WallCompass, AHalfGainTakesOutHalfTheError) {
  Room room = Room::corridor(0.0);
  CompassParams p = every_step();
  p.gain = 0.5;
  WallCompass compass(p);
  compass.fix(room.scan(0.0), 0.0, 0.0);
  const auto fix = compass.fix(room.scan(0.0), deg_to_rad(-4.0), 1.0);
  ASSERT_TRUE(fix);
  EXPECT_NEAR(*fix, deg_to_rad(2.0), deg_to_rad(0.1));
}

TEST(WallCompass, LeavesAloneWallsOutsideItsWindow) {
  WallCompass compass(every_step());
  Room square = Room::corridor(0.0);
  compass.fix(square.scan(0.0), 0.0, 0.0);
  // A wing built at 30 degrees, or a heading already 30 degrees off: no fix either way.
  Room wing = Room::corridor(deg_to_rad(30.0));
  EXPECT_FALSE(compass.fix(wing.scan(0.0), 0.0, 1.0));
  // A quarter turn is the same direction: a heading 90 degrees off is no error.
  const auto fix = compass.fix(square.scan(0.0), std::numbers::pi / 2, 2.0);
  ASSERT_TRUE(fix);
  EXPECT_NEAR(*fix, 0.0, deg_to_rad(0.1));
}

TEST(WallCompass, ARoundHallGivesNoDirectionAndNoFix) {
  // Cut into straight pieces, a round wall has some in any window; they agree on nothing.
  WallCompass compass(every_step());
  Room hall = Room::round_hall();
  std::vector<WallCompass::Piece> pieces;
  compass.pieces_of(hall.scan(0.01), pieces);
  ASSERT_GE(pieces.size(), 10u);   // straight enough, piece by piece
  EXPECT_FALSE(compass.fix(hall.scan(0.01), 0.0, 0.0));
  EXPECT_FALSE(compass.direction());
  Room square = Room::corridor(0.0);
  compass.fix(square.scan(0.0), 0.0, 1.0);
  ASSERT_TRUE(compass.direction());
  EXPECT_FALSE(compass.fix(hall.scan(0.01), 0.0, 2.0));
}

TEST(WallCompass, WantsEnoughStraightWallAndKeepsItsPeriod) {
  CompassParams p = every_step();
  p.period_s = 1.0;
  WallCompass compass(p);
  Room open;   // nothing in range
  EXPECT_FALSE(compass.fix(open.scan(), 0.0, 0.0));
  EXPECT_FALSE(compass.direction());
  Room room = Room::corridor(0.0);
  EXPECT_FALSE(compass.fix(room.scan(), 0.0, 0.5));   // within the period of the last try
  EXPECT_FALSE(compass.direction());
  compass.fix(room.scan(), 0.0, 1.0);
  EXPECT_TRUE(compass.direction());
  EXPECT_FALSE(compass.fix(room.scan(), 0.05, 1.5));
  EXPECT_TRUE(compass.fix(room.scan(), 0.05, 2.0));
}

TEST(WallCompass, LearnsASteadyDriftAndHoldsTheHeadingWhereNoWallIsInSight) {
  // A robot in a corridor whose odometric heading gains 2 deg/min, stepped at
  // 10 Hz: after 20 minutes the rate is learnt, and 2 minutes with no wall
  // in sight then turn the heading by well under the drift's 4 degrees.
  CompassParams p;
  p.enabled = true;
  WallCompass compass(p);
  Room room = Room::corridor(0.0);
  Room open;
  const ScanView walls = room.scan(0.01), nothing = open.scan();
  const double drift = deg_to_rad(2.0) / 60.0;
  double heading = 0.0, t = 0.0;
  for (; t < 1200.0; t += 0.1) {
    heading += drift * 0.1;
    heading += compass.step(walls, heading, 0.0, t, 0.1);
  }
  EXPECT_NEAR(compass.rate(), drift, 0.05 * drift);
  EXPECT_LT(std::abs(heading), deg_to_rad(0.2));
  for (const double end = t + 120.0; t < end; t += 0.1) {
    heading += drift * 0.1;
    heading += compass.step(nothing, heading, 0.0, t, 0.1);
  }
  EXPECT_LT(std::abs(heading), deg_to_rad(0.4));
  // Turning fast, it takes no fix.
  const double before = heading + deg_to_rad(3.0);
  EXPECT_NEAR(compass.step(walls, before, 1.0, t + 1.0, 0.1), -compass.rate() * 0.1, 1e-12);
}

TEST(WallCompass, DoesNothingWhenOff) {
  CompassParams p = every_step();
  p.enabled = false;
  WallCompass compass(p);
  Room room = Room::corridor(0.0);
  EXPECT_FALSE(compass.fix(room.scan(), 0.0, 0.0));
  EXPECT_FALSE(compass.fix(room.scan(), 0.1, 1.0));
}

}  // namespace
