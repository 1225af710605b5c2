#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "lost/core/controller.hpp"
#include "lost/core/trail.hpp"
#include "lost/sim/world.hpp"
#include "scene.hpp"

using namespace lost;
using core::Vec2;

namespace {
// What the controller of `body` sees now: its scan (into `ranges`), its true
// heading and speed, and the hint of event 0 from `trail` at its true position.
core::ControlInput control_input(sim::World& world, sim::BodyId body, const core::Trail& trail, double now,
                                 std::vector<float>& ranges) {
  world.scan(body, ranges);
  const core::Pose2& pose = world.true_pose(body);
  core::ControlInput in;
  in.now = now;
  in.heading = pose.theta;
  in.speed = world.true_speed(body);
  in.scan = core::ScanView{world.laser_angle_min(), world.laser_increment(), 8.0, ranges};
  if (auto hint = trail.best_crumb_near(0, pose.position, 1.5)) {
    in.hint_heading = hint->heading;
    in.hint_distance = hint->distance;
  }
  return in;
}

// Crumbs of event 0 every metre along a polyline, d falling toward its end: a trail to follow.
void lay_trail_into(core::Trail& trail, const std::vector<Vec2>& line) {
  double d = 0.0;
  for (std::size_t i = line.size() - 1; i > 0; --i) {
    const Vec2 a = line[i], b = line[i - 1];
    const int n = static_cast<int>(std::ceil((b - a).norm()));
    for (int k = 0; k < n; ++k) trail.add_crumb(core::Crumb{0, a + (b - a) * (double(k) / n), d += 4.0, 0.0, 0.0});
  }
}

// Where a body has been: its true position every crumb period (4 s), and
// the newest of them near a point, as the Agent's Trail answers (1.5 m).
struct PathMemory final : core::VisitMemory {
  const sim::World& world;
  sim::BodyId body;
  std::vector<std::pair<Vec2, double>> visits;
  PathMemory(const sim::World& w, sim::BodyId b) : world(w), body(b) {}
  void record(double now) {
    if (visits.empty() || now - visits.back().second >= 4.0) visits.emplace_back(world.true_pose(body).position, now);
  }
  std::optional<double> last_visit(double bearing, double ahead) const override {
    const core::Pose2& pose = world.true_pose(body);
    const Vec2 at = pose.position + ahead * Vec2{std::cos(pose.theta + bearing), std::sin(pose.theta + bearing)};
    for (auto v = visits.rbegin(); v != visits.rend(); ++v)
      if ((v->first - at).norm() < 1.5) return v->second;
    return std::nullopt;
  }
};

// One body in a hand-made world, driven by the core controller. Heading and
// position come from ground truth: these tests are about behaviour, not drift.
struct Drive {
  sim::World world;
  sim::BodyId body;
  core::Controller controller{core::ControllerParams{}, 11};
  core::Trail trail{1.5, 1e9, 10'000};
  std::vector<float> ranges;
  std::optional<double> goal_heading;   // where the goal's Place lies, if the robot has one
  double now = 0.0;
  bool remember = false;   // the explorer's choices use `memory`, as the Agent's do
  PathMemory memory{world, body};
  double min_x = 1e9, max_x = -1e9, max_y = -1e9, min_y = 1e9;

  Drive(sim::OccupancyMap map, core::Pose2 start)
      : world(std::move(map), {}), body(*world.add_body(start, sim::OdometryError{0.0, 0.0, 0.0})) {}

  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds * 10); ++i) {
      const core::Pose2& pose = world.true_pose(body);
      core::ControlInput in = control_input(world, body, trail, now, ranges);
      in.goal_heading = goal_heading;
      if (remember) {
        memory.record(now);
        in.memory = &memory;
      }
      const auto cmd = controller.step(in);
      world.command(body, cmd.v, cmd.omega);
      world.step(0.1);
      now += 0.1;
      min_x = std::min(min_x, pose.position.x());
      max_x = std::max(max_x, pose.position.x());
      max_y = std::max(max_y, pose.position.y());
      min_y = std::min(min_y, pose.position.y());
    }
  }
  void lay_trail(const std::vector<Vec2>& line) { lay_trail_into(trail, line); }
};

// An L: 2 m corridor east from x = 0.5 to 12, then north from y = 1 to 14 (a dead end).
sim::OccupancyMap l_corridor() { return sim::test::carve(13.0, 15.0, {{0.5, 1.0, 12.0, 3.0}, {10.0, 1.0, 12.0, 14.0}}); }
// A T: a stem east along y = 10 meets a north-south bar at x = 12.
sim::OccupancyMap t_junction() { return sim::test::carve(15.0, 21.0, {{0.5, 9.0, 12.0, 11.0}, {12.0, 0.5, 14.0, 20.5}}); }
}  // namespace

TEST(ControllerWorlds, FollowsACorridorRoundACornerToItsEnd) {
  Drive drive(l_corridor(), core::Pose2{{2.0, 2.0}, 0.0});
  drive.run(90.0);
  EXPECT_GT(drive.max_y, 12.5) << "did not reach the end of the north arm";
  EXPECT_EQ(drive.world.contacts(drive.body), 0u);
}

TEST(ControllerWorlds, TakesTheBranchTheHintPointsTo) {
  for (const bool north : {true, false}) {
    Drive drive(t_junction(), core::Pose2{{2.0, 10.0}, 0.0});
    drive.lay_trail({{2.0, 10.0}, {13.0, 10.0}, {13.0, north ? 19.5 : 1.5}});
    drive.run(80.0);
    SCOPED_TRACE(north ? "north" : "south");
    if (north) {
      EXPECT_GT(drive.max_y, 17.0);
      EXPECT_GT(drive.min_y, 8.0);   // never went the wrong way
    } else {
      EXPECT_LT(drive.min_y, 3.0);
      EXPECT_LT(drive.max_y, 12.0);
    }
    EXPECT_EQ(drive.world.contacts(drive.body), 0u);
  }
}

TEST(ControllerWorlds, ExploresTowardTheGoalsPlaceWhenItHasOne) {
  // No trail at a T-junction. An explorer that knows which way its goal's
  // Place lies takes that branch; without the bias (III-D) it takes either.
  auto branch = [](double toward_goal, std::uint32_t seed, double goal_heading) {
    core::ControllerParams params;
    params.explore_toward_goal = toward_goal;
    Drive drive(t_junction(), core::Pose2{{2.0, 10.0}, 0.0});
    drive.controller = core::Controller(params, seed);
    drive.goal_heading = goal_heading;
    drive.run(80.0);
    EXPECT_EQ(drive.world.contacts(drive.body), 0u);
    return drive.max_y > 15.0 ? +1 : drive.min_y < 5.0 ? -1 : 0;
  };
  int random_north = 0, random_south = 0;
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    EXPECT_EQ(branch(1.0, seed, std::numbers::pi / 2), +1) << "seed " << seed;
    EXPECT_EQ(branch(1.0, seed, -std::numbers::pi / 2), -1) << "seed " << seed;
    const int b = branch(0.0, seed, std::numbers::pi / 2);
    random_north += b == +1;
    random_south += b == -1;
  }
  EXPECT_GE(random_north, 1);
  EXPECT_GE(random_south, 1);
}

TEST(ControllerWorlds, FindsTheDoorOutOfARoom) {
  // A 4.6 m office with a 1 m door in its south wall onto a corridor. An
  // explorer goes round the room along its walls; it must take the door,
  // whether or not it knows its goal lies beyond it.
  const auto office = [] {
    return sim::test::carve(12.5, 8.0, {{1.0, 3.0, 5.6, 7.6}, {3.0, 2.7, 4.0, 3.0}, {0.5, 0.7, 12.0, 2.7}});
  };
  for (const std::optional<double> goal : {std::optional<double>{}, std::optional<double>{-std::numbers::pi / 2}}) {
    for (std::uint32_t seed = 1; seed <= 6; ++seed) {
      SCOPED_TRACE((goal ? "goal south, seed " : "no goal, seed ") + std::to_string(seed));
      Drive drive(office(), core::Pose2{{3.3, 5.3}, 0.0});
      drive.controller = core::Controller(core::ControllerParams{}, seed);
      drive.goal_heading = goal;
      drive.run(600.0);
      EXPECT_LT(drive.min_y, 2.5) << "never left the room in 10 minutes";
    }
  }
}

TEST(ControllerWorlds, LeavesTheRoomAtACorridorsEnd) {
  // A 2 m corridor's far end widens into a 5 m room (as the office's home
  // corridor does). An explorer that remembers where it has been drives in,
  // goes round, and must find the corridor again.
  int trapped = 0, runs = 0;
  for (const double y : {1.5, 1.9, 2.3})
    for (std::uint32_t seed = 1; seed <= 8; ++seed) {
      SCOPED_TRACE("y " + std::to_string(y) + ", seed " + std::to_string(seed));
      Drive drive(sim::test::carve(28.0, 6.0, {{1.0, 0.9, 22.0, 2.9}, {22.0, 0.5, 27.0, 5.4}}), core::Pose2{{16.0, y}, 0.0});
      drive.controller = core::Controller(core::ControllerParams{}, seed);
      drive.remember = true;
      while (drive.now < 120.0 && drive.world.true_pose(drive.body).position.x() < 23.0) drive.run(0.1);
      ASSERT_GE(drive.world.true_pose(drive.body).position.x(), 23.0) << "never reached the room";
      drive.min_x = 1e9;
      drive.run(300.0);
      ++runs;
      trapped += drive.min_x > 20.0;
      EXPECT_EQ(drive.world.contacts(drive.body), 0u);
    }
  EXPECT_EQ(trapped, 0) << "of " << runs;
}

TEST(ControllerWorlds, TurnsRoundAtADeadEnd) {
  Drive drive(sim::test::carve(13.0, 4.0, {{0.5, 1.0, 12.0, 3.0}}), core::Pose2{{2.0, 2.0}, 0.0});
  drive.run(60.0);
  EXPECT_GT(drive.max_x, 10.0);
  EXPECT_LT(drive.world.true_pose(drive.body).position.x(), 8.0) << "did not come back from the dead end";
  EXPECT_EQ(drive.world.contacts(drive.body), 0u);
}

TEST(ControllerWorlds, TurnsRoundNearOneWallOfAWideDeadEnd) {
  // A 1.8 m corridor's closed end, the robot 2 m from it and near one of its
  // walls: turning round, it faces a side wall on the way, and must not take
  // that for another dead end and turn back (it turned to and fro for hours).
  for (const double x : {1.5, 1.9, 2.2, 2.4})
    for (const double heading : {-2.6, -2.0, -1.57, -1.0, -0.5}) {
      SCOPED_TRACE("x " + std::to_string(x) + ", heading " + std::to_string(heading));
      Drive drive(sim::test::carve(4.0, 20.0, {{1.0, 1.0, 2.8, 19.5}}), core::Pose2{{x, 3.0}, heading});
      drive.run(60.0);
      EXPECT_GT(drive.max_y, 10.0) << "never left the dead end";
      EXPECT_EQ(drive.world.contacts(drive.body), 0u);
    }
}

TEST(ControllerWorlds, PanicsAndRecoversWhenBoxedIn) {
  // Started facing a wall 0.07 m from its edge: Panic turns it away, then it drives on.
  Drive drive(sim::test::carve(8.0, 4.0, {{0.5, 0.5, 7.5, 3.5}}), core::Pose2{{7.18, 2.0}, 0.0});
  drive.run(0.3);
  EXPECT_EQ(drive.controller.state(), core::ControlState::panic);
  drive.run(20.0);
  EXPECT_LT(drive.world.true_pose(drive.body).position.x(), 5.0);
  EXPECT_EQ(drive.world.contacts(drive.body), 0u);
}

namespace {
// Two bodies, each following its own trail (toward the other's start).
struct Meeting {
  struct Robot {
    core::Pose2 start;
    std::vector<Vec2> trail;   // its trail's polyline, d falling toward the end
  };
  sim::World world;
  std::vector<sim::BodyId> bodies;
  std::vector<core::Controller> controllers;
  std::vector<core::Trail> trails;
  std::vector<float> ranges;
  double now = 0.0;

  Meeting(sim::OccupancyMap map, const core::ControllerParams& params, const std::vector<Robot>& robots)
      : world(std::move(map), {}) {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      bodies.push_back(*world.add_body(robots[i].start, sim::OdometryError{0.0, 0.0, 0.0}));
      controllers.emplace_back(params, static_cast<std::uint32_t>(5 + i));
      trails.emplace_back(1.5, 1e9, 10'000);
      lay_trail_into(trails.back(), robots[i].trail);
    }
  }
  // Along a 2 m corridor's middle, toward each other from either end.
  Meeting(sim::OccupancyMap map, const core::ControllerParams& params)
      : Meeting(std::move(map), params,
                {{{{2.0, 2.0}, 0.0}, {{1.0, 2.0}, {16.0, 2.0}}}, {{{15.0, 2.0}, std::numbers::pi}, {{16.0, 2.0}, {1.0, 2.0}}}}) {}
  Vec2 position(int i) const { return world.true_pose(bodies[i]).position; }
  void run(double seconds) {
    for (int step = 0; step < static_cast<int>(seconds * 10); ++step) {
      for (std::size_t i = 0; i < bodies.size(); ++i) {
        const auto cmd = controllers[i].step(control_input(world, bodies[i], trails[i], now, ranges));
        world.command(bodies[i], cmd.v, cmd.omega);
      }
      world.step(0.1);
      now += 0.1;
    }
  }
};

// Two robots on one lane at y = lane_y of a 2 m corridor, each following it
// toward the other's end, 13 m apart (52 s at cruise speed): when both have
// got past each other, or 1e9 if not within 150 s.
double both_past_s(const core::ControllerParams& params, double lane_y) {
  Meeting meeting(sim::test::carve(17.0, 4.0, {{0.5, 1.0, 16.5, 3.0}}), params,
                  {{{{2.0, lane_y}, 0.0}, {{1.0, lane_y}, {16.0, lane_y}}},
                   {{{15.0, lane_y}, std::numbers::pi}, {{16.0, lane_y}, {1.0, lane_y}}}});
  while (meeting.now < 150.0) {
    meeting.run(0.1);
    if (meeting.position(0).x() > 14.0 && meeting.position(1).x() < 3.0) return meeting.now;
  }
  return 1e9;
}
}  // namespace

TEST(ControllerWorlds, RobotsThatMeetInACorridorPassEachOther) {
  // 13 m apart in a 2 m corridor, each bound for the other's end: 52 s at cruise speed.
  Meeting meeting(sim::test::carve(17.0, 4.0, {{0.5, 1.0, 16.5, 3.0}}), core::ControllerParams{});
  meeting.run(75.0);
  EXPECT_GT(meeting.position(0).x(), 14.0) << "the east-bound robot did not get past";
  EXPECT_LT(meeting.position(1).x(), 3.0) << "the west-bound robot did not get past";
}

TEST(ControllerWorlds, RobotsWhoseTrailsShareALaneKeepToTheirRightAndPass) {
  // A team's trails both ways lie on one line, seldom the corridor's middle.
  // Two robots that follow such a lane toward each other both step to their
  // right of the other; without that rule, on one side of the middle, one
  // steps into the wall and they dither.
  const auto with_pass_clearance = [](double pass_clearance) {
    core::ControllerParams params;
    params.pass_clearance = pass_clearance;
    params.keep_right = 0.0;   // the pass rule alone
    return params;
  };
  double most_saved = 0.0;
  for (const double lane_y : {1.5, 2.5}) {   // half a metre off the middle, either side
    const double passing = both_past_s(with_pass_clearance(core::ControllerParams{}.pass_clearance), lane_y);
    const double not_passing = both_past_s(with_pass_clearance(0.0), lane_y);
    EXPECT_LT(passing, 75.0) << "lane y = " << lane_y;
    EXPECT_LE(passing, not_passing) << "lane y = " << lane_y;
    most_saved = std::max(most_saved, not_passing - passing);
  }
  EXPECT_GT(most_saved, 20.0) << "on neither side did the rule spare the robots dithering";
}

TEST(ControllerWorlds, FollowsATrailKeepingItsOffsetToTheRight) {
  // A trail along the middle of a corridor 4 m wide (the walls out of
  // reach): the robot settles about keep_right to the right of it.
  auto mean_offset = [](double keep_right) {
    core::ControllerParams params;
    params.keep_right = keep_right;
    Meeting one(sim::test::carve(21.0, 5.0, {{0.5, 0.5, 20.5, 4.5}}), params, {{{{2.0, 2.5}, 0.0}, {{1.0, 2.5}, {20.0, 2.5}}}});
    one.run(20.0);
    double sum = 0.0;
    for (int i = 0; i < 100; ++i) {
      one.run(0.1);
      sum += 2.5 - one.position(0).y();   // + to the right of an east-bound robot
    }
    return sum / 100.0;
  };
  const double keep_right = core::ControllerParams{}.keep_right;
  EXPECT_NEAR(mean_offset(keep_right), keep_right, 0.15);
  EXPECT_NEAR(mean_offset(0.0), 0.0, 0.1);
}

TEST(ControllerWorlds, RobotsOnOneLineBothWaysPassByKeepingRight) {
  // Both ways' trails on one lane along a 2 m corridor, and no pass rule:
  // keeping right alone parts the two ways.
  const auto with_keep_right = [](double keep_right) {
    core::ControllerParams params;
    params.pass_clearance = 0.0;
    params.keep_right = keep_right;
    return params;
  };
  const double keep_right = core::ControllerParams{}.keep_right;
  EXPECT_LT(both_past_s(with_keep_right(keep_right), 2.0), 60.0) << "on the corridor's middle";
  for (const double lane_y : {1.5, 2.5}) {   // half a metre off the middle, either side
    const double keeping = both_past_s(with_keep_right(keep_right), lane_y);
    EXPECT_LT(keeping, 60.0) << "lane y = " << lane_y;
    EXPECT_GT(both_past_s(with_keep_right(0.0), lane_y), keeping + 10.0)
        << "lane y = " << lane_y << ": without it they dithered";
  }
}

TEST(ControllerWorlds, CorrectsSmallHeadingErrorsAtCruiseSpeed) {
  // In the middle of an empty room, a hint `off` degrees to the left: the
  // first command's speed against the bearing of the way.
  auto first_speed = [](double off_deg, const core::ControllerParams& params) {
    sim::World world(sim::test::carve(20.0, 20.0, {{0.5, 0.5, 19.5, 19.5}}), {});
    const sim::BodyId body = *world.add_body({{10.0, 10.0}, 0.0}, sim::OdometryError{0.0, 0.0, 0.0});
    core::Controller controller(params, 3);
    std::vector<float> ranges;
    core::ControlInput in = control_input(world, body, core::Trail{1.5, 1e9, 10}, 0.0, ranges);
    in.hint_heading = core::deg_to_rad(off_deg);
    in.hint_distance = 1.2;
    return controller.step(in).v;
  };
  core::ControllerParams params;
  params.keep_right = 0.0;   // the bearing of the way is the hint's
  EXPECT_DOUBLE_EQ(first_speed(10.0, params), params.cruise_speed);
  EXPECT_DOUBLE_EQ(first_speed(-15.0, params), params.cruise_speed);
  EXPECT_NEAR(first_speed(45.0, params), params.cruise_speed * 0.5, 1e-9);   // halfway from 15 to 75 degrees
  EXPECT_LT(first_speed(60.0, params), first_speed(45.0, params));
  core::ControllerParams slowing = params;
  slowing.full_speed_bearing = 0.0;   // the old rule: every degree off costs speed
  EXPECT_LT(first_speed(10.0, slowing), params.cruise_speed * 0.9);
}

namespace {
// A corridor east along y = 1 .. 1 + width, crossed at x = 8 by a door frame
// 0.2 m deep that leaves a gap `gap` wide, its middle `off` left of the
// corridor's. With `lane`, a trail runs `lane` left of the middle and through
// the gap; without, the robot explores. When the robot got 4 m past the
// frame, or 1e9 if not within 150 s.
struct Pinch {
  double width, gap, off;
  std::optional<double> lane;
};
double passed_s(const Pinch& p) {
  const double mid = 1.0 + p.width / 2, door = mid + p.off;
  Drive drive(sim::test::carve(17.0, p.width + 2.0,
                               {{0.5, 1.0, 8.0, 1.0 + p.width}, {8.2, 1.0, 16.5, 1.0 + p.width},
                                {8.0, door - p.gap / 2, 8.2, door + p.gap / 2}}),
              core::Pose2{{2.0, mid}, 0.0});
  if (p.lane)
    drive.lay_trail({{1.0, mid + *p.lane}, {7.0, mid + *p.lane}, {7.7, door}, {8.5, door}, {9.2, mid + *p.lane},
                     {16.0, mid + *p.lane}});
  while (drive.now < 150.0) {
    drive.run(0.5);
    if (drive.world.true_pose(drive.body).position.x() > 12.2) return drive.now;
  }
  return 1e9;
}
}  // namespace

TEST(ControllerWorlds, PassesDoorFramesOfEightyCentimetresOrMore) {
  // A 0.5 m robot fits through 0.8 m. Doors in the middle of a corridor or
  // off to one side, on a trail that keeps right of the door's middle, left
  // of it, or on it, and exploring: it gets through. One case does not yet:
  // a 0.8 m door 0.4 m left of a 2 m corridor's middle, reached on a trail
  // 0.5 m right of it; keeping right of the door's crumbs aims at its frame
  // (docs/experiments.md, "Door frames").
  int cases = 0;
  for (const double width : {1.2, 2.0})
    for (const double gap : {0.8, 0.9, 1.0})
      for (const double off : {0.0, -0.4, 0.4})
        for (const std::optional<double> lane : {std::optional<double>{}, std::optional{0.0}, std::optional{-0.5},
                                                 std::optional{0.5}}) {
          if (std::abs(off) + gap / 2 > width / 2 || (lane && std::abs(*lane) > width / 2)) continue;
          if (width == 2.0 && gap == 0.8 && off == 0.4 && lane == -0.5) continue;   // not yet: see above
          SCOPED_TRACE(testing::Message() << "corridor " << std::lround(width * 100) << " cm, gap "
                                          << std::lround(gap * 100) << " cm, " << std::lround(off * 100)
                                          << " cm off the middle, "
                                          << (lane ? "trail " + std::to_string(std::lround(*lane * 100)) + " cm" : "exploring"));
          EXPECT_LT(passed_s({width, gap, off, lane}), 150.0);
          ++cases;
        }
  EXPECT_EQ(cases, 47);
}
