#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "lost/core/reading.hpp"

using namespace lost::core;

namespace {
// The reading rules without homing in and circling (they have tests of their own below).
ReadingParams trail_only() {
  ReadingParams p;
  p.home_in_m = 0.0;
  p.circle_radius_m = 0.0;
  return p;
}

// A trail of Event 0 along the x axis, d falling toward +x: the goal lies that way.
struct TrailAlongX {
  Trail trail{1.5, 240.0, 1000};
  TrailReader reader{trail_only(), 1.5, 1};
  TrailAlongX() {
    for (int i = 0; i <= 20; ++i) trail.add_crumb(Crumb{0, {1.0 * i, 0.0}, 100.0 - 4.0 * i, 0.0, 0.0, false});
  }
};
}  // namespace

TEST(TrailReader, GivesTheLowestDInReach) {
  TrailAlongX s;
  const auto hint = s.reader.read(s.trail, 0, {5.0, 0.0}, 1.0);
  ASSERT_TRUE(hint);
  EXPECT_DOUBLE_EQ(hint->d, 100.0 - 4.0 * 6);   // the crumb 1 m ahead, not the one underfoot
}

TEST(TrailReader, NeverClimbsBackToAHigherDThanItHasReached) {
  TrailAlongX s;
  // At the trail's end the best crumb in reach is underfoot: d = 20 is reached.
  ASSERT_TRUE(s.reader.read(s.trail, 0, {19.8, 0.0}, 1.0));
  // Back at 17 m (within forget_distance_m), every crumb in reach has d > 20: no hint.
  EXPECT_FALSE(s.reader.read(s.trail, 0, {17.0, 0.0}, 2.0));
  // Far enough away the memory clears and the trail leads again.
  EXPECT_TRUE(s.reader.read(s.trail, 0, {14.0, 0.0}, 3.0));
}

TEST(TrailReader, SetsTheTrailAsideWhereItSaysTheGoalIsButNoEventCame) {
  TrailAlongX s;
  s.trail.add_crumb(Crumb{0, {25.0, 0.0}, 2.0, 0.0, 0.0, false});   // "the goal is here"
  EXPECT_FALSE(s.reader.read(s.trail, 0, {25.1, 0.0}, 10.0));
  EXPECT_FALSE(s.reader.read(s.trail, 0, {20.0, 0.0}, 10.0 + ReadingParams{}.search_s - 1.0));   // still searching
  EXPECT_TRUE(s.reader.read(s.trail, 0, {20.0, 0.0}, 10.0 + ReadingParams{}.search_s + 1.0));
}

TEST(TrailReader, SetsTheTrailAsideWhenTheHintsStopGettingBetter) {
  TrailAlongX s;
  const ReadingParams p;
  // Beside the trail (0.9 m off it, never within reach of its crumbs), pacing 2 m to and fro.
  for (double t = 0.0; t <= p.stuck_after_s; t += 1.0)
    ASSERT_TRUE(s.reader.read(s.trail, 0, {12.5 - 2.0 * (static_cast<int>(t) % 2), 0.9}, t)) << t;
  EXPECT_FALSE(s.reader.read(s.trail, 0, {12.5, 0.9}, p.stuck_after_s + 1.0));
}

TEST(TrailReader, ANewGoalForgetsTheSearchAndTheProgress) {
  TrailAlongX s;
  s.trail.add_crumb(Crumb{0, {25.0, 0.0}, 2.0, 0.0, 0.0, false});
  EXPECT_FALSE(s.reader.read(s.trail, 0, {25.1, 0.0}, 10.0));   // searching now
  s.reader.new_goal();
  EXPECT_TRUE(s.reader.read(s.trail, 0, {20.0, 0.0}, 11.0));
}

namespace {
// TrailAlongX with the goal's own Place at (21, 0), where its trail ends.
struct TrailToAPlace : TrailAlongX {
  explicit TrailToAPlace(ReadingParams params) {
    trail.experience(0, {21.0, 0.0}, 0.0);
    reader = TrailReader(params, 1.5, 1);
  }
};
ReadingParams homing(double home_in_m, double circle_radius_m) {
  ReadingParams p;
  p.home_in_m = home_in_m;
  p.circle_radius_m = circle_radius_m;
  return p;
}
}  // namespace

TEST(TrailReader, HomesInOnTheGoalsOwnPlaceWhenNear) {
  TrailToAPlace s(homing(2.5, 0.0));
  const auto far = s.reader.read(s.trail, 0, {15.0, 0.0}, 1.0);
  ASSERT_TRUE(far);
  EXPECT_EQ(s.reader.last_reason(), ReadReason::hint) << "6 m off: the trail leads";
  const auto near = s.reader.read(s.trail, 0, {19.0, 0.9}, 2.0);
  ASSERT_TRUE(near);
  EXPECT_EQ(s.reader.last_reason(), ReadReason::home_in);
  EXPECT_DOUBLE_EQ(near->d, 0.0);
  EXPECT_NEAR((near->target - Vec2{21.0, 0.0}).norm(), 0.0, 1e-12);
  TrailToAPlace off(homing(0.0, 0.0));
  off.reader.read(off.trail, 0, {19.0, 0.9}, 2.0);
  EXPECT_EQ(off.reader.last_reason(), ReadReason::hint) << "home_in_m 0: the crumbs alone";
}

TEST(TrailReader, DoesNotHomeInOnAPlaceTheLaserShowsBeyondAWall) {
  TrailToAPlace s(homing(2.5, 0.0));
  std::vector<float> ranges(181, 8.0f);
  for (int i = 60; i <= 120; ++i) ranges[i] = 0.8f;   // a wall 0.8 m ahead, across 60 degrees
  const ScanView scan{-std::numbers::pi / 2, deg_to_rad(1.0), 8.0, ranges};
  const LineOfSight sight(scan, Pose2{{19.0, 0.0}, 0.0}, ReadingParams{}.sight_tolerance_m);   // facing the Place, 2 m off
  s.reader.read(s.trail, 0, {19.0, 0.0}, 1.0, &sight);
  EXPECT_EQ(s.reader.last_reason(), ReadReason::hint);
  s.reader.read(s.trail, 0, {19.0, 0.0}, 2.0);
  EXPECT_EQ(s.reader.last_reason(), ReadReason::home_in) << "no scan: nothing hides it";
}

TEST(TrailReader, StopsHomingOnAPlaceThatProvesOffUntilTheNextGoal) {
  TrailToAPlace s(homing(2.5, 0.0));
  s.reader.read(s.trail, 0, {19.5, 0.0}, 1.0);
  ASSERT_EQ(s.reader.last_reason(), ReadReason::home_in);
  // At the Place by this frame, and no Event came: the trail leads again.
  s.reader.read(s.trail, 0, {20.8, 0.1}, 2.0);
  EXPECT_EQ(s.reader.last_reason(), ReadReason::hint);
  s.reader.read(s.trail, 0, {19.5, 0.0}, 3.0);
  EXPECT_EQ(s.reader.last_reason(), ReadReason::hint);
  s.reader.new_goal();
  s.reader.read(s.trail, 0, {19.5, 0.0}, 4.0);
  EXPECT_EQ(s.reader.last_reason(), ReadReason::home_in);
  // With circling on, a Place that proves off is circled.
  TrailToAPlace c(homing(2.5, 1.5));
  c.reader.read(c.trail, 0, {19.5, 0.0}, 1.0);
  EXPECT_FALSE(c.reader.read(c.trail, 0, {20.8, 0.1}, 2.0));
  EXPECT_EQ(c.reader.last_reason(), ReadReason::goal_not_here);
  ASSERT_TRUE(c.reader.read(c.trail, 0, {20.8, 0.1}, 3.0));
  EXPECT_EQ(c.reader.last_reason(), ReadReason::circling);
}

TEST(TrailReader, CirclesWhereTheGoalShouldBeBeforeExploring) {
  // The trail's end says "here" (d 2 at x = 21, the Place), and no Event comes.
  const double radius = 1.5;
  TrailToAPlace s(homing(0.0, radius));
  s.trail.add_crumb(Crumb{0, {21.0, 0.0}, 2.0, 0.0, 0.0, false});
  EXPECT_FALSE(s.reader.read(s.trail, 0, {20.9, 0.0}, 10.0));
  EXPECT_EQ(s.reader.last_reason(), ReadReason::goal_not_here);
  // Eight points round the Place in turn, the first on the robot's side; each
  // is the hint until the robot reaches it.
  Vec2 at{20.9, 0.0};
  std::vector<Vec2> visited;
  double now = 10.0;
  for (int step = 0; step < 100; ++step) {
    const auto hint = s.reader.read(s.trail, 0, at, now += 1.0);
    if (!hint) break;
    ASSERT_EQ(s.reader.last_reason(), ReadReason::circling);
    EXPECT_NEAR((hint->target - Vec2{21.0, 0.0}).norm(), radius, 1e-9);
    if (visited.empty() || (visited.back() - hint->target).norm() > 1e-9) visited.push_back(hint->target);
    at = hint->target;   // got there
  }
  ASSERT_EQ(visited.size(), 8u);
  EXPECT_NEAR((visited.front() - Vec2{21.0 - radius, 0.0}).norm(), 0.0, 1e-9);
  EXPECT_EQ(s.reader.last_reason(), ReadReason::searching) << "then it explores for search_s";
  EXPECT_FALSE(s.reader.read(s.trail, 0, at, now + ReadingParams{}.search_s - 1.0));
  EXPECT_TRUE(s.reader.read(s.trail, 0, {15.0, 0.0}, now + ReadingParams{}.search_s + 1.0));
}

TEST(TrailReader, SkipsAPointOfTheCircleItCannotReach) {
  const ReadingParams p = homing(0.0, 1.5);
  TrailToAPlace s(p);
  s.trail.add_crumb(Crumb{0, {21.0, 0.0}, 2.0, 0.0, 0.0, false});
  s.reader.read(s.trail, 0, {20.9, 0.0}, 10.0);
  const auto first = s.reader.read(s.trail, 0, {20.9, 0.0}, 11.0);
  ASSERT_TRUE(first);
  const auto held = s.reader.read(s.trail, 0, {20.9, 0.0}, 11.0 + p.circle_leg_s - 1.0);
  ASSERT_TRUE(held);
  EXPECT_NEAR((held->target - first->target).norm(), 0.0, 1e-12);
  const auto next = s.reader.read(s.trail, 0, {20.9, 0.0}, 11.0 + p.circle_leg_s + 1.0);
  ASSERT_TRUE(next);
  EXPECT_GT((next->target - first->target).norm(), 1.0);
}

namespace {
// The laser's ranges in a corridor along x with walls `half_width_m` either side of the robot.
void walls_either_side(std::vector<float>& ranges, double half_width_m) {
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const double s = std::abs(std::sin(deg_to_rad(static_cast<double>(i) - 90.0)));
    if (s > 1e-6) ranges[i] = static_cast<float>(std::min(8.0, half_width_m / s));
  }
}

// A robot at (20.9, 0) facing +x, toward the Place at (21, 0), in a corridor
// 2 m wide along x (walls at y = +-1) or on open floor.
struct ScanAtTheTrailsEnd {
  std::vector<float> ranges;
  ScanView view;
  explicit ScanAtTheTrailsEnd(bool corridor) : ranges(181, std::numeric_limits<float>::infinity()) {
    if (corridor) walls_either_side(ranges, 1.0);
    view = ScanView{-std::numbers::pi / 2, deg_to_rad(1.0), 8.0, ranges};
  }
};
}  // namespace

TEST(TrailReader, CirclesAndHomesInOnlyOnOpenFloorWhenAskedTo) {
  ReadingParams p = homing(2.5, 1.5);
  p.open_floor_m = 1.5;
  for (const bool corridor : {false, true}) {
    SCOPED_TRACE(corridor ? "in a corridor" : "on open floor");
    const ScanAtTheTrailsEnd scan(corridor);
    TrailToAPlace s(p);
    s.trail.add_crumb(Crumb{0, {21.0, 0.0}, 2.0, 0.0, 0.0, false});
    const Vec2 at{19.5, 0.0};
    const LineOfSight sight(scan.view, Pose2{at, 0.0}, p.sight_tolerance_m);
    s.reader.read(s.trail, 0, at, 1.0, &sight);
    EXPECT_EQ(s.reader.last_reason(), corridor ? ReadReason::hint : ReadReason::home_in);
    // The trail's end reached with no Event: a circle on open floor, a search at once in the corridor.
    const Vec2 end{20.9, 0.0};
    const LineOfSight there(scan.view, Pose2{end, 0.0}, p.sight_tolerance_m);
    s.reader.read(s.trail, 0, end, 2.0, &there);
    s.reader.read(s.trail, 0, end, 3.0, &there);
    EXPECT_EQ(s.reader.last_reason(), corridor ? ReadReason::searching : ReadReason::circling);
  }
}

namespace {
// A zigzag trail of Event 0 along x: crumbs 1 m apart, 0.3 m either side of
// the axis, d falling toward +x; and a laser at `at` facing +x that sees 8 m
// everywhere unless told otherwise.
struct Zigzag {
  Trail trail{1.5, 240.0, 1000};
  TrailReader reader;
  std::vector<float> ranges = std::vector<float>(181, 8.0f);
  explicit Zigzag(ReadingParams p) : reader(p, 1.5, 1) {
    for (int i = 1; i <= 10; ++i)
      trail.add_crumb(Crumb{0, {1.0 * i, i % 2 ? 0.3 : -0.3}, 100.0 - 4.0 * i, 0.0, 0.0, false});
  }
  std::optional<Hint> read(const Vec2& at, double now = 1.0) {
    const ScanView scan{-std::numbers::pi / 2, deg_to_rad(1.0), 8.0, ranges};
    const LineOfSight sight(scan, Pose2{at, 0.0}, ReadingParams{}.sight_tolerance_m);
    return reader.read(trail, 0, at, now, &sight);
  }
};
ReadingParams looking_ahead(double look_ahead_m, double chord_m, double open_look_ahead_m = 0.0) {
  ReadingParams p = trail_only();
  p.look_ahead_m = look_ahead_m;
  p.look_ahead_chord_m = chord_m;
  p.open_look_ahead_m = open_look_ahead_m;
  return p;
}
}  // namespace

TEST(TrailReader, LooksAheadToTheFarthestCrumbOfTheWayInViewAndInReach) {
  Zigzag s(looking_ahead(2.25, 0.75));
  const auto hint = s.read({0.0, 0.0});
  ASSERT_TRUE(hint);
  EXPECT_EQ(s.reader.last_reason(), ReadReason::ahead);
  // (1, 0.3) is the lowest d within r; (2, -0.3) is 2.02 m off and the chord
  // to it passes 0.45 m from (1, 0.3); (3, 0.3) is beyond 2.25 m.
  EXPECT_NEAR((hint->target - Vec2{2.0, -0.3}).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(hint->d, 100.0 - 4.0 * 2);
  EXPECT_NEAR(hint->distance, std::hypot(2.0, 0.3), 1e-12);
  EXPECT_NEAR(hint->heading, std::atan2(-0.3, 2.0), 1e-12);

  Zigzag off(looking_ahead(0.0, 0.75));
  const auto near = off.read({0.0, 0.0});
  ASSERT_TRUE(near);
  EXPECT_EQ(off.reader.last_reason(), ReadReason::hint) << "look_ahead_m 0: II-D's hint alone";
  EXPECT_NEAR((near->target - Vec2{1.0, 0.3}).norm(), 0.0, 1e-12);

  Zigzag blind(looking_ahead(2.25, 0.75));
  ASSERT_TRUE(blind.reader.read(blind.trail, 0, {0.0, 0.0}, 1.0));
  EXPECT_EQ(blind.reader.last_reason(), ReadReason::hint) << "no laser to vouch for the way: no look ahead";
}

TEST(TrailReader, DoesNotLookAheadToACrumbTheLaserShowsBehindSomething) {
  Zigzag s(looking_ahead(2.25, 0.75));
  for (int i = 70; i <= 85; ++i) s.ranges[i] = 1.2f;   // a post 1.2 m off, from -20 to -5 degrees: (2, -0.3) is at -8.5
  const auto hint = s.read({0.0, 0.0});
  ASSERT_TRUE(hint);
  EXPECT_EQ(s.reader.last_reason(), ReadReason::hint);
  EXPECT_NEAR((hint->target - Vec2{1.0, 0.3}).norm(), 0.0, 1e-12);
}

TEST(TrailReader, LooksAheadOnlyAlongAChordThatHugsTheWay) {
  // At 0.75 m the chord from the robot to (2, -0.3) passes 0.45 m from (1, 0.3); at 0.4 m that is too far.
  Zigzag tight(looking_ahead(2.25, 0.4));
  const auto hint = tight.read({0.0, 0.0});
  ASSERT_TRUE(hint);
  EXPECT_EQ(tight.reader.last_reason(), ReadReason::hint);
  EXPECT_NEAR((hint->target - Vec2{1.0, 0.3}).norm(), 0.0, 1e-12);
}

TEST(TrailReader, LooksFurtherAheadOnlyOverOpenFloor) {
  const ReadingParams p = looking_ahead(2.25, 0.75, 6.0);
  // Open floor: (5, 0.3) is 5.01 m off, its chord passes within 0.54 m of
  // every crumb it skips, and the laser sees past the points open_floor_m
  // either side of it along its length; (6, -0.3) is beyond 6 m.
  Zigzag open(p);
  const auto far = open.read({0.0, 0.0});
  ASSERT_TRUE(far);
  EXPECT_EQ(open.reader.last_reason(), ReadReason::ahead);
  EXPECT_NEAR((far->target - Vec2{5.0, 0.3}).norm(), 0.0, 1e-12);

  // A corridor 2 m wide: walls hide the points beside the chord, so no crumb beyond look_ahead_m counts.
  Zigzag corridor(p);
  walls_either_side(corridor.ranges, 1.0);
  const auto near = corridor.read({0.0, 0.0});
  ASSERT_TRUE(near);
  EXPECT_EQ(corridor.reader.last_reason(), ReadReason::ahead);
  EXPECT_NEAR((near->target - Vec2{2.0, -0.3}).norm(), 0.0, 1e-12);

  // A wall along one side only is enough to keep the reader to look_ahead_m.
  Zigzag by_a_wall(p);
  std::vector<float> corridor_ranges(by_a_wall.ranges.size(), 8.0f);
  walls_either_side(corridor_ranges, 1.0);
  std::copy_n(corridor_ranges.begin(), 90, by_a_wall.ranges.begin());   // bearings -90 to -1 degrees: the right
  const auto beside = by_a_wall.read({0.0, 0.0});
  ASSERT_TRUE(beside);
  EXPECT_NEAR((beside->target - Vec2{2.0, -0.3}).norm(), 0.0, 1e-12);

  // So is a post 1.2 m off at bearings 45 to 60 degrees: it hides the point
  // beside the first quarter of the chord to (5, 0.3) (at 54 degrees), though
  // not the one beside its middle (at 34).
  Zigzag by_a_post(p);
  for (std::size_t i = 135; i <= 150; ++i) by_a_post.ranges[i] = 1.2f;
  const auto short_of_it = by_a_post.read({0.0, 0.0});
  ASSERT_TRUE(short_of_it);
  EXPECT_NEAR((short_of_it->target - Vec2{2.0, -0.3}).norm(), 0.0, 1e-12);
}
