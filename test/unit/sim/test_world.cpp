#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "lost/core/odometry.hpp"
#include "lost/sim/rough_angles.hpp"
#include "lost/sim/shortest_path.hpp"
#include "lost/sim/world.hpp"
#include "scene.hpp"

using namespace lost::sim;
using lost::core::deg_to_rad;
using lost::core::Pose2;
using lost::core::Vec2;

namespace {
// A 10 m x 6 m room (walls 0.5 m thick), noise-free unless a test adds it.
struct Room {
  LaserParams laser = [] { LaserParams l; l.range_noise = 0.0; return l; }();
  World world{test::carve(11.0, 7.0, {{0.5, 0.5, 10.5, 6.5}}), {{"home", {2.0, 2.0}, 1.0}, {"source", {9.0, 5.0}, 1.0}},
              BodyParams{}, laser, 3};
  OdometryError exact{0.0, 0.0, 0.0};
};
}  // namespace

TEST(Laser, RangesMatchKnownGeometry) {
  Room r;
  const BodyId id = *r.world.add_body(Pose2{{3.0, 3.0}, 0.0}, r.exact);
  std::vector<float> ranges;
  r.world.scan(id, ranges);
  ASSERT_EQ(ranges.size(), 361u);
  EXPECT_NEAR(ranges[180], 7.5, 0.05);   // straight ahead to x = 10.5
  EXPECT_NEAR(ranges[360], 3.5, 0.05);   // +90 degrees to y = 6.5
  EXPECT_NEAR(ranges[0], 2.5, 0.05);     // -90 degrees to y = 0.5
  // 45 degrees left: the wall y = 6.5 at 3.5 * sqrt(2).
  EXPECT_NEAR(ranges[270], 3.5 * std::sqrt(2.0), 0.08);
}

TEST(Laser, OtherBodiesShowUpAndRangeIsCapped) {
  Room r;
  const BodyId a = *r.world.add_body(Pose2{{1.5, 3.5}, 0.0}, r.exact);
  r.world.add_body(Pose2{{4.5, 3.5}, 0.0}, r.exact);
  std::vector<float> ranges;
  r.world.scan(a, ranges);
  EXPECT_NEAR(ranges[180], 3.0 - 0.25, 1e-3);   // the other disc's near edge
  EXPECT_NEAR(ranges[178], 2.75, 0.05);
  EXPECT_GT(ranges[160], 5.0);                   // beams past the disc see the far wall
  EXPECT_LE(*std::max_element(ranges.begin(), ranges.end()), 8.0f);
}

TEST(Laser, NoiseIsSmallAndSeeded) {
  Room r;
  r.laser.range_noise = 0.01;
  World noisy(test::carve(11.0, 7.0, {{0.5, 0.5, 10.5, 6.5}}), {}, BodyParams{}, r.laser, 3);
  const BodyId id = *noisy.add_body(Pose2{{3.0, 3.0}, 0.0}, r.exact);
  std::vector<float> a, b;
  noisy.scan(id, a);
  noisy.scan(id, b);
  EXPECT_NE(a, b);
  EXPECT_NEAR(a[180], 7.5, 0.06);
}

TEST(Kinematics, AccelerationAndSpeedLimits) {
  Room r;
  const BodyId id = *r.world.add_body(Pose2{{1.5, 3.5}, 0.0}, r.exact);
  r.world.command(id, 5.0, 0.0);   // beyond the top speed
  r.world.step(0.1);
  EXPECT_NEAR(r.world.true_speed(id), 0.05, 1e-12);   // 0.5 m/s^2 for 0.1 s
  for (int i = 0; i < 30; ++i) r.world.step(0.1);
  EXPECT_NEAR(r.world.true_speed(id), BodyParams{}.max_speed, 1e-12);
}

TEST(Kinematics, ArcMatchesUnicycleModel) {
  Room r;
  const BodyId id = *r.world.add_body(Pose2{{5.0, 2.0}, 0.0}, r.exact);
  r.world.command(id, 0.25, 0.25);   // a 1 m radius circle
  for (int i = 0; i < 40; ++i) r.world.step(0.1);   // ramp-up done
  const Pose2 before = r.world.true_pose(id);
  for (int i = 0; i < 10; ++i) r.world.step(0.1);
  const Pose2 after = r.world.true_pose(id);
  EXPECT_NEAR(lost::core::wrap_angle(after.theta - before.theta), 0.25, 1e-9);
  // Chord of the arc; midpoint sub-steps are exact to O(dtheta^2) per step.
  EXPECT_NEAR((after.position - before.position).norm(), 2.0 * std::sin(0.125), 1e-4);
}

TEST(Collisions, WallsStopBodiesWithoutTunnelling) {
  Room r;
  const BodyId id = *r.world.add_body(Pose2{{9.0, 3.5}, 0.0}, r.exact);
  r.world.command(id, 0.75, 0.0);
  for (int i = 0; i < 20; ++i) r.world.step(0.5);   // huge steps: 0.375 m each at top speed
  const Pose2& p = r.world.true_pose(id);
  EXPECT_LE(p.position.x(), 10.5 - 0.25 + 1e-9);
  EXPECT_GT(p.position.x(), 9.8);
  EXPECT_GT(r.world.contacts(id), 0u);
  EXPECT_TRUE(r.world.free_of_walls(p.position));
}

TEST(Collisions, BodiesNeverOverlapAndCanMoveApart) {
  Room r;
  const BodyId a = *r.world.add_body(Pose2{{3.0, 3.5}, 0.0}, r.exact);
  const BodyId b = *r.world.add_body(Pose2{{5.0, 3.5}, std::numbers::pi}, r.exact);
  EXPECT_FALSE(r.world.add_body(Pose2{{3.2, 3.5}, 0.0}, r.exact));   // overlapping start refused
  EXPECT_FALSE(r.world.add_body(Pose2{{0.3, 3.5}, 0.0}, r.exact));   // inside a wall
  r.world.command(a, 0.5, 0.0);
  r.world.command(b, 0.5, 0.0);
  for (int i = 0; i < 60; ++i) {
    r.world.step(0.1);
    ASSERT_GE((r.world.true_pose(a).position - r.world.true_pose(b).position).norm(), 0.5 - 1e-9);
  }
  EXPECT_GT(r.world.contacts(a) + r.world.contacts(b), 0u);
  r.world.command(b, 0.0, 0.0);
  r.world.command(a, -0.3, 0.0);   // backing away is always possible
  for (int i = 0; i < 20; ++i) r.world.step(0.1);
  EXPECT_GT((r.world.true_pose(a).position - r.world.true_pose(b).position).norm(), 0.7);
}

TEST(OdometryError, HeadingDriftAccumulatesAtItsRate) {
  // Driving for t minutes with drift X gives a heading error of X t, within noise.
  World world(test::carve(202.0, 6.0, {{0.5, 0.5, 201.5, 5.5}}), {}, BodyParams{}, LaserParams{}, 9);
  for (const double drift : {2.0, -1.0, 10.0}) {
    const BodyId id = *world.add_body(Pose2{{1.0 + (drift < 0 ? 2 : 0), 1.0 + 1.5 * (drift > 5)}, 0.0},
                                      OdometryError{drift, 0.01, 0.005});
    lost::core::Odometry odo(BodyParams{}.wheel_base);
    world.command(id, 0.25, 0.0);
    const double minutes = 10.0;
    for (int i = 0; i < static_cast<int>(minutes * 600); ++i) {
      world.step(0.1);
      odo.integrate(world.take_odometry(id));
    }
    const double error_deg = lost::core::rad_to_deg(lost::core::wrap_angle(odo.pose().theta - world.true_pose(id).theta));
    EXPECT_NEAR(error_deg, drift * minutes, 1.0) << "drift " << drift;
    // The wheel-scale error shows as odometric distance 1% long.
    EXPECT_NEAR(odo.odometer() / world.distance_travelled(id), 1.01, 0.003);
    world.set_active(id, false);
  }
}

TEST(OdometryError, SameSeedSameReadings) {
  auto run = [] {
    World world(test::carve(11.0, 7.0, {{0.5, 0.5, 10.5, 6.5}}), {}, BodyParams{}, LaserParams{}, 5);
    const BodyId id = *world.add_body(Pose2{{2.0, 3.0}, 0.0}, OdometryError{1.0, 0.0, 0.02});
    world.command(id, 0.25, 0.1);
    double sum = 0.0;
    for (int i = 0; i < 100; ++i) {
      world.step(0.1);
      sum += world.take_odometry(id).left;
    }
    return sum;
  };
  EXPECT_EQ(run(), run());
}

TEST(Events, RaisedOnlyForTheGoalWithinItsRadius) {
  Room r;
  const BodyId id = *r.world.add_body(Pose2{{2.5, 2.0}, 0.0}, r.exact);
  r.world.set_goal(id, "source");
  r.world.step(0.1);
  EXPECT_TRUE(r.world.take_events(id).empty());   // at home, but home is not the goal
  r.world.set_goal(id, "home");
  r.world.step(0.1);
  EXPECT_EQ(r.world.take_events(id), std::vector<std::string>{"home"});
  r.world.step(0.1);
  EXPECT_TRUE(r.world.take_events(id).empty());   // once per arrival, not every step
}

TEST(ShortestPath, StraightInOpenRoomAndAroundAWall) {
  World open(test::carve(11.0, 7.0, {{0.5, 0.5, 10.5, 6.5}}), {});
  auto straight = shortest_path(open.field(), {1.5, 1.5}, {9.5, 5.5}, 0.25);
  ASSERT_TRUE(straight);
  EXPECT_NEAR(straight->length, std::hypot(8.0, 4.0), 0.05);
  // A U: the path must go round the wall between two bays.
  World u(test::carve(11.0, 7.0, {{0.5, 0.5, 4.5, 6.5}, {6.5, 0.5, 10.5, 6.5}, {0.5, 5.0, 10.5, 6.5}}), {});
  auto around = shortest_path(u.field(), {2.5, 1.0}, {8.5, 1.0}, 0.25);
  ASSERT_TRUE(around);
  EXPECT_GT(around->length, 2 * (5.0 - 1.0 - 0.25) + 2.0);
  EXPECT_FALSE(shortest_path(u.field(), {2.5, 1.0}, {0.1, 0.1}, 0.25));   // goal in a wall
}

TEST(ShortestPath, FindsADetourFiveTimesTheStraightLine) {
  // Two bays side by side, joined by a gap at the top of the wall between
  // them; start and goal 1.5 m apart across that wall. The path is several
  // times the straight line, past every bound but the last.
  World bays(test::carve(12.0, 6.0, {{0.5, 0.5, 5.5, 5.5}, {6.0, 0.5, 11.5, 5.5}, {5.5, 4.5, 6.0, 5.5}}), {});
  const auto path = shortest_path(bays.field(), {5.0, 1.0}, {6.5, 1.0}, 0.25);
  ASSERT_TRUE(path);
  // Up to the gap (the wall's top at y = 4.5, the disc's centre 0.25 above
  // it) and down again: at least twice from y = 1.0 to y = 4.75, and no more
  // than the path up at x = 5.0, across at y = 4.75 and down at x = 6.5.
  EXPECT_GT(path->length, 2 * 3.75);
  EXPECT_LT(path->length, 3.75 + 1.5 + 3.75);
}

TEST(RoughAngles, StayWithinTheSlackThatCastEdgesAllows) {
  // cast_edges widens each edge's beams by 1e-4 rad: the error must stay below half of it.
  double worst = 0.0;
  for (int i = -400; i <= 400; ++i)
    for (int j = -400; j <= 400; ++j) {
      const double y = i * 0.0125, x = j * 0.0125;
      if (i == 0 && j == 0) continue;
      worst = std::max(worst, std::abs(lost::sim::rough_atan2(y, x) - std::atan2(y, x)));
    }
  EXPECT_LT(worst, 2e-5);
  EXPECT_EQ(lost::sim::rough_atan2(0.0, 0.0), 0.0);
  EXPECT_NEAR(lost::sim::rough_atan2(1.0, 0.0), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(lost::sim::rough_atan2(0.0, -1.0), std::numbers::pi, 1e-12);
  for (double a = -9.4; a <= 9.4; a += 0.01)
    EXPECT_NEAR(lost::sim::rough_wrap(a), std::remainder(a, 2.0 * std::numbers::pi), 1e-12) << a;
}

TEST(Laser, WallEdgeCastingAgreesWithSphereTracing) {
  // Random poses in the corridors and rooms of a small office: the scan agrees
  // with the distance-field reference to a map cell, but for the rare beam that
  // grazes a door jamb's corner, where the two may fairly differ.
  World world(test::carve(14.0, 12.0, {{0.5, 1.0, 12.0, 3.0}, {10.0, 1.0, 12.0, 11.0}, {2.0, 3.0, 3.0, 3.2},
                                       {1.0, 3.2, 6.0, 8.0}, {6.0, 5.0, 10.0, 6.0}}),
              {}, BodyParams{}, LaserParams{0.0, 361, 8.0, 0.0}, 1);
  LaserParams exact;
  exact.range_noise = 0.0;
  World scanner(test::carve(14.0, 12.0, {{0.5, 1.0, 12.0, 3.0}, {10.0, 1.0, 12.0, 11.0}, {2.0, 3.0, 3.0, 3.2},
                                         {1.0, 3.2, 6.0, 8.0}, {6.0, 5.0, 10.0, 6.0}}),
                {}, BodyParams{}, exact, 1);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> x(0.0, 14.0), y(0.0, 12.0), th(-3.14159, 3.14159);
  int poses = 0, beams = 0, disagree = 0;
  while (poses < 200) {
    const Pose2 pose{{x(rng), y(rng)}, th(rng)};
    if (!scanner.free_of_walls(pose.position)) continue;
    auto id = scanner.add_body(pose, OdometryError{});
    ASSERT_TRUE(id);
    std::vector<float> ranges;
    scanner.scan(*id, ranges);
    for (int i = 0; i < 361; ++i) {
      const double angle = pose.theta + scanner.laser_angle_min() + i * scanner.laser_increment();
      const double ref = scanner.cast_ray(pose.position, angle, 8.0);
      if (std::abs(ranges[i] - ref) > 0.08) ++disagree;
      ++beams;
    }
    scanner.set_active(*id, false);
    ++poses;
  }
  EXPECT_EQ(beams, 200 * 361);
  EXPECT_LT(disagree, beams / 500) << disagree << " of " << beams << " beams disagree";
}

TEST(Laser, SeesBothSideWallsOfACorridor) {
  LaserParams exact;
  exact.range_noise = 0.0;
  World world(test::carve(13.0, 4.0, {{0.5, 1.0, 12.0, 3.0}}), {}, BodyParams{}, exact, 1);
  for (const double x : {2.0, 6.0, 10.2, 11.0}) {
    const BodyId id = *world.add_body(Pose2{{x, 2.0}, 0.0}, OdometryError{});
    std::vector<float> ranges;
    world.scan(id, ranges);
    EXPECT_NEAR(ranges[360], 1.0, 1e-3) << x;
    EXPECT_NEAR(ranges[0], 1.0, 1e-3) << x;
    EXPECT_NEAR(ranges[180], std::min(12.0 - x, 8.0), 1e-3) << x;
    for (int i = 0; i < 361; ++i)
      EXPECT_NEAR(ranges[i], world.cast_ray({x, 2.0}, world.laser_angle_min() + i * world.laser_increment(), 8.0), 0.08)
          << "x " << x << " beam " << i;
    world.set_active(id, false);
  }
}
