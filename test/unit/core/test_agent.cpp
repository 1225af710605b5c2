#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <numbers>
#include <optional>
#include <span>
#include <vector>

#include "lost/core/agent.hpp"

using namespace lost::core;

namespace {
// An agent in an empty world: a scan with no returns, wheels rolling straight.
struct OpenWorld {
  std::vector<float> ranges = std::vector<float>(361, 8.0f);
  AgentConfig config;
  OpenWorld() {
    config.name = "ant";
    config.task = {"source", "home"};
    config.start_event = "home";
  }
  StepInput input(double now, double ds) const {
    StepInput in;
    in.now = now;
    in.odometry = {ds, ds};
    in.scan = ScanView{-std::numbers::pi / 2, std::numbers::pi / 360, 8.0, ranges};
    return in;
  }
};
}  // namespace

TEST(AgentConfig, ChecksNameTaskAndStartEvent) {
  OpenWorld w;
  EXPECT_FALSE(check_config(w.config));
  AgentConfig c = w.config;
  c.start_event = "nowhere";
  ASSERT_TRUE(check_config(c));
  EXPECT_EQ(check_config(c)->code, ConfigError::unknown_start_event);
  c = w.config;
  c.task.clear();
  EXPECT_EQ(check_config(c)->code, ConfigError::empty_task);
  c = w.config;
  c.lost.decay_s = -1.0;
  EXPECT_EQ(check_config(c)->code, ConfigError::bad_parameter);
  c = w.config;
  c.controller.full_speed_bearing = c.controller.stop_bearing;   // no slope left between them
  ASSERT_TRUE(check_config(c));
  EXPECT_EQ(check_config(c)->code, ConfigError::bad_parameter);
  EXPECT_NE(check_config(c)->message.find("full_speed_bearing"), std::string::npos);
}

TEST(Agent, StartsAtHomePlaceAndSeeksTheFirstGoal) {
  OpenWorld w;
  Agent agent(w.config, 0.0);
  ASSERT_EQ(agent.trail().places().size(), 1u);
  EXPECT_EQ(agent.events().name(agent.trail().places()[0].event), "home");
  EXPECT_EQ(agent.events().name(agent.task().goal()), "source");
}

TEST(Agent, SwitchedOnKnowingNoEventItIsSilentUntilItMeetsOneOfTheTasks) {
  OpenWorld w;
  w.config.start_event = "";
  ASSERT_FALSE(check_config(w.config));
  Agent agent(w.config, 0.0);
  EXPECT_TRUE(agent.trail().places().empty());
  for (int i = 1; i <= 100; ++i) EXPECT_FALSE(agent.step(w.input(i * 0.1, 0.025)).broadcast) << i;   // nothing to say
  const std::vector<std::string> home{"home"};   // not the goal, but the first Event of its task that it meets
  auto in = w.input(10.1, 0.025);
  in.events = home;
  EXPECT_TRUE(agent.step(in).trips.empty());     // it began nowhere: no trip
  ASSERT_EQ(agent.trail().places().size(), 1u);
  EXPECT_NEAR(agent.trail().place(*agent.events().find("home"))->location.x(), 101 * 0.025, 1e-9);
  EXPECT_EQ(agent.events().name(agent.task().goal()), "source");
  EXPECT_EQ(agent.counters().events_ignored, 0u);
  std::optional<TrailPacket> sent;
  for (int i = 102; i <= 160 && !sent; ++i) sent = agent.step(w.input(i * 0.1, 0.025)).broadcast;
  ASSERT_TRUE(sent);
  ASSERT_EQ(sent->crumbs.size(), 1u);
  EXPECT_EQ(sent->crumbs[0].event, "home");
  EXPECT_LT(sent->crumbs[0].d, 6.0);   // since it met home, not since it was switched on
}

TEST(Agent, DropsCrumbsEverySWhileMovingAndKeepsItsOwn) {
  OpenWorld w;
  Agent agent(w.config, 0.0);
  int broadcasts = 0;
  for (int i = 1; i <= 200; ++i) {   // 20 s at 10 Hz, 0.025 m per step
    auto out = agent.step(w.input(i * 0.1, 0.025));
    if (out.broadcast) {
      ++broadcasts;
      ASSERT_EQ(out.broadcast->crumbs.size(), 1u);
      EXPECT_EQ(out.broadcast->crumbs[0].event, "home");
      EXPECT_NEAR(out.broadcast->crumbs[0].d, i * 0.1, 1e-9);
      EXPECT_EQ(out.broadcast->places.size(), 1u);
    }
  }
  EXPECT_EQ(broadcasts, 5);   // t = 4, 8, 12, 16, 20
  EXPECT_EQ(agent.trail().crumb_count(), 5u);
  EXPECT_EQ(agent.counters().trails_sent, 5u);
}

TEST(Agent, GoalEventSetsPlaceAndCompletesATrip) {
  OpenWorld w;
  Agent agent(w.config, 0.0);
  for (int i = 1; i <= 100; ++i) agent.step(w.input(i * 0.1, 0.02));
  const std::vector<std::string> events{"home", "source"};   // home is not the goal: ignored
  auto in = w.input(10.1, 0.02);
  in.events = events;
  auto out = agent.step(in);
  ASSERT_EQ(out.trips.size(), 1u);
  EXPECT_EQ(agent.events().name(out.trips[0].to), "source");
  EXPECT_NEAR(out.trips[0].distance, 101 * 0.02, 1e-9);
  EXPECT_EQ(agent.counters().events_ignored, 1u);
  EXPECT_EQ(agent.events().name(agent.task().goal()), "home");
  const Place* source = agent.trail().place(*agent.events().find("source"));
  ASSERT_NE(source, nullptr);
  EXPECT_NEAR(source->location.x(), 101 * 0.02, 1e-9);
}

TEST(Agent, MergesOthersIgnoresItsEchoAndCountsRejections) {
  OpenWorld w;
  Agent agent(w.config, 0.0);
  TrailPacket other{"bug", 1, 5.0, {{"home", {0.0, 0.0}}}, {{"home", {1.0, 0.0}, 4.0, 5.0}}};
  TrailPacket echo = other;
  echo.robot = "ant";
  TrailPacket hostile = other;
  hostile.robot = "fly";
  hostile.crumbs[0].d = -3.0;
  const std::vector<const TrailPacket*> received{&other, &echo, &hostile};
  auto in = w.input(0.1, 0.0);
  in.received = received;
  agent.step(in);
  EXPECT_EQ(agent.counters().trails_received, 2u);
  EXPECT_EQ(agent.counters().trails_merged, 1u);
  EXPECT_EQ(agent.counters().echoes_ignored, 1u);
  EXPECT_EQ(agent.counters().rejected[static_cast<std::size_t>(Reject::negative_distance)], 1u);
  EXPECT_EQ(agent.trail().crumb_count(), 1u);
}

TEST(Agent, SaysWhichTeamMateTheHintCameFromAndWhy) {
  OpenWorld w;
  Agent agent(w.config, 0.0);
  auto in = w.input(0.1, 0.0);
  agent.step(in);
  EXPECT_EQ(agent.read_reason(), ReadReason::nothing_in_reach);
  EXPECT_EQ(agent.goal_source(), GoalSource::none);
  TrailPacket fly{"fly", 1, 5.0, {{"home", {0.0, 0.0}}}, {{"source", {1.0, 0.0}, 40.0, 5.0}}};
  TrailPacket bug{"bug", 1, 5.0, {{"home", {0.0, 0.0}}}, {{"source", {0.0, 1.0}, 20.0, 5.0}}};
  const std::vector<const TrailPacket*> received{&fly, &bug};
  in = w.input(0.2, 0.0);
  in.received = received;
  agent.step(in);
  ASSERT_TRUE(agent.last_hint());
  EXPECT_EQ(agent.sender_name(agent.last_hint()->sender), "bug");   // the lower d
  EXPECT_EQ(agent.read_reason(), ReadReason::hint);
  agent.step(w.input(4.3, 0.0));                                   // the explorer's goal is refreshed once per S
  EXPECT_EQ(agent.goal_source(), GoalSource::team_trail);          // no source Place of its own yet
  EXPECT_EQ(agent.sender_name(0), "ant");                          // its own crumbs
  EXPECT_EQ(agent.sender_name(999), "");
}

TEST(Agent, FollowsTheHintTowardTheGoal) {
  // A crumb of the goal Event ahead and to the left: the controller turns toward it.
  OpenWorld w;
  Agent agent(w.config, 0.0);
  TrailPacket other{"bug", 1, 5.0, {{"home", {0.0, 0.0}}}, {{"source", {0.7, 0.7}, 4.0, 5.0}}};
  const std::vector<const TrailPacket*> received{&other};
  auto in = w.input(0.1, 0.0);
  in.received = received;
  auto out = agent.step(in);
  ASSERT_TRUE(agent.last_hint());
  EXPECT_EQ(agent.state(), ControlState::follow);
  EXPECT_GT(out.command.omega, 0.3);
  EXPECT_GT(out.command.v, 0.0);
}

namespace {
// A team-mate's crumb that the Agent steers for but never reaches: its wheels
// take it `span` metres forward along x and back, over and over (0: they do
// not turn at all), while the crumb stays within the read radius and out of
// reach. While `in_the_way` is set, team-mate fly stands there and sends a
// crumb every 4 s.
struct ChaseWithoutProgress {
  OpenWorld w;
  Agent agent{w.config, 0.0};
  double t = 0.1;
  double x = 0.0, dir = 1.0;
  explicit ChaseWithoutProgress(double span) : span_(span) {
    TrailPacket other{"bug", 1, 5.0, {{"home", {0.0, 0.0}}}, {{"source", {0.5 * span, 0.6}, 40.0, 5.0}}};
    const std::vector<const TrailPacket*> received{&other};
    auto in = w.input(t, 0.0);
    in.received = received;
    agent.step(in);
  }
  void run_until(double until) {
    while (t < until) {
      t += 0.1;
      double ds = 0.0;
      if (span_ > 0.0) {
        if (x + dir * 0.02 > span_ || x + dir * 0.02 < 0.0) dir = -dir;
        ds = dir * 0.02;
        x += ds;
      }
      auto in = w.input(t, ds);
      std::optional<TrailPacket> fly;
      std::vector<const TrailPacket*> received;
      if (in_the_way && t >= next_fly) {
        fly = TrailPacket{"fly", seq++, t, {{"home", {0.0, 0.0}}}, {{"home", *in_the_way, 50.0, t}}};
        received.push_back(&*fly);
        in.received = received;
        next_fly = t + 4.0;
      }
      agent.step(in);
    }
  }
  std::optional<Vec2> in_the_way;
  std::uint32_t seq = 1;
  double next_fly = 0.0;
  double span_;
};
}  // namespace

TEST(Agent, SetsTheTrailAsideWhenTheHintsStopGettingCloserToTheGoal) {
  // Moving to and fro over 2.6 m: after stuck_after_s with no lower d, the
  // Agent explores for search_s, then reads again.
  ChaseWithoutProgress chase(2.6);
  ASSERT_TRUE(chase.agent.last_hint());
  const ReadingParams p = chase.w.config.reading;
  chase.run_until(p.stuck_after_s - 1.0);
  EXPECT_TRUE(chase.agent.last_hint()) << "still within stuck_after_s";
  chase.run_until(p.stuck_after_s + 1.0);
  EXPECT_FALSE(chase.agent.last_hint()) << "stuck: the trail is set aside";
  EXPECT_EQ(chase.agent.state(), ControlState::explore);
  chase.run_until(p.stuck_after_s + p.search_s + 2.0);
  EXPECT_TRUE(chase.agent.last_hint()) << "the search is over: it reads the trail again";
}

TEST(Agent, SetsTheTrailAsideSoonerWhenItChasesHintsOnTheSpot) {
  // The wheels do not turn: after still_after_s, not stuck_after_s.
  ChaseWithoutProgress chase(0.0);
  const ReadingParams p = chase.w.config.reading;
  ASSERT_LT(p.still_after_s + 2.0, p.stuck_after_s);
  chase.run_until(p.still_after_s - 1.0);
  EXPECT_TRUE(chase.agent.last_hint());
  chase.run_until(p.still_after_s + 1.0);
  EXPECT_FALSE(chase.agent.last_hint()) << "on the spot: the trail is set aside";
}

TEST(Agent, WaitsOutATeamMateInTheWayButNotForever) {
  // On the spot again, but team-mate fly stands 2 m ahead: two robots meeting
  // at a junction. The still rule waits while fly is near and for
  // still_after_s after its last crumb; the stuck rule still ends a long wait.
  const ReadingParams p = OpenWorld{}.config.reading;
  ASSERT_LT(2.0, p.meeting_radius_m);
  {
    ChaseWithoutProgress chase(0.0);
    chase.in_the_way = Vec2{2.0, 0.0};
    chase.run_until(p.still_after_s + 5.0);
    EXPECT_TRUE(chase.agent.last_hint()) << "fly in the way: the still rule waits";
    chase.run_until(p.stuck_after_s - 1.0);
    EXPECT_TRUE(chase.agent.last_hint());
    chase.run_until(p.stuck_after_s + 1.0);
    EXPECT_FALSE(chase.agent.last_hint()) << "stuck for stuck_after_s: the trail is set aside all the same";
  }
  {
    ChaseWithoutProgress chase(0.0);
    chase.in_the_way = Vec2{2.0, 0.0};
    chase.run_until(10.0);   // fly's crumbs come at t = 0.2, 4.2 and 8.2
    chase.in_the_way.reset();
    chase.run_until(8.2 + p.still_after_s - 1.0);
    EXPECT_TRUE(chase.agent.last_hint());
    chase.run_until(8.2 + p.still_after_s + 1.0);
    EXPECT_FALSE(chase.agent.last_hint()) << "fly has gone: the still rule sets the trail aside";
  }
  {
    ChaseWithoutProgress chase(0.0);
    chase.in_the_way = Vec2{p.meeting_radius_m + 1.0, 0.0};   // fly is busy elsewhere
    chase.run_until(p.still_after_s + 1.0);
    EXPECT_FALSE(chase.agent.last_hint());
  }
}

namespace {
// Two trails from team-mate bug, which knows both Places: its crumbs show
// home at one time (on its first trip) or, with `looped`, at two (it has
// been back home, so its drift is out of its frame).
std::vector<TrailPacket> team_mate_knowing(Vec2 source, bool looped) {
  const std::vector<NamedPlace> places{{"home", {0.0, 0.0}}, {"source", source}};
  return {TrailPacket{"bug", 1, 10.0, places, {{"home", {30.0, 30.0}, 9.0, 10.0}}},
          TrailPacket{"bug", 2, 20.0, places, {{"home", {30.0, 30.0}, looped ? 2.0 : 19.0, 20.0}}}};
}

// A robot whose odometric heading gains `drift` rad/s while it truly drives
// straight along x at 0.25 m/s from home toward a source 20 m away, and a
// team-mate's trails heard on the way.
struct DriftingFirstTrip {
  OpenWorld w;
  double drift = deg_to_rad(10.0) / 60.0;

  // `team` is heard on the way; `after_arrival`, 2 s after the arrival at
  // source, while the robot stands there.
  Agent drive(const std::vector<TrailPacket>& team, const std::vector<TrailPacket>& after_arrival = {}) {
    Agent agent(w.config, 0.0);
    std::vector<const TrailPacket*> received, later;
    for (const auto& p : team) received.push_back(&p);
    for (const auto& p : after_arrival) later.push_back(&p);
    const int last = after_arrival.empty() ? 800 : 850;
    for (int i = 1; i <= last; ++i) {
      const bool driving = i <= 800;
      StepInput in = w.input(i * 0.1, driving ? 0.025 : 0.0);
      in.odometry = wheel_increment_for(driving ? 0.025 : 0.0, drift * 0.1, w.config.wheel_base_m);
      if (i == 1) in.received = received;
      if (i == 820) in.received = later;
      const std::vector<std::string> arrived{"source"};
      if (i == 800) in.events = arrived;
      agent.step(in);
    }
    return agent;
  }
};
}  // namespace

TEST(Agent, FirstArrivalAtASecondPlaceLearnsTheDriftFromTeamMates) {
  // Optimistic policy: the robots started aligned, so the team-mate's way from
  // home to source is the way this robot should have measured. Its own way is
  // turned by the drift it gathered (10 deg/min over 80 s): taking the rate
  // that explains the difference out of its path puts source, and the robot, where they are.
  DriftingFirstTrip trip;
  const Agent agent = trip.drive(team_mate_knowing({20.0, 0.0}, true));
  EXPECT_NEAR(rad_to_deg(agent.drift_estimate()) * 60.0, 10.0, 0.3);
  EXPECT_EQ(agent.counters().drift_updates, 1u);
  const Place* source = agent.trail().place(*agent.events().find("source"));
  ASSERT_NE(source, nullptr);
  EXPECT_NEAR(source->location.x(), 20.0, 0.1);
  EXPECT_NEAR(source->location.y(), 0.0, 0.1);
  EXPECT_NEAR(agent.pose().theta, 0.0, deg_to_rad(0.5));

  // Without a team-mate that knows source, nothing to learn from yet.
  const Agent alone = trip.drive({});
  EXPECT_EQ(alone.drift_estimate(), 0.0);
  EXPECT_GT(alone.trail().place(*alone.events().find("source"))->location.y(), 1.0);
}

TEST(Agent, LearnsNoDriftFromATeamMateStillOnItsFirstTrip) {
  // This robot does not drift. Bug's source lies 14 degrees off, where its
  // own drift put it on its first trip. Until bug has been back to a Place,
  // its frame is not the one they started in: nothing to learn from it.
  DriftingFirstTrip trip;
  trip.drift = 0.0;
  const Vec2 drifted_source{19.4, -4.8};
  const Agent careful = trip.drive(team_mate_knowing(drifted_source, false));
  EXPECT_EQ(careful.drift_estimate(), 0.0);
  EXPECT_NEAR((careful.trail().place(*careful.events().find("source"))->location - Vec2{20.0, 0.0}).norm(), 0.0, 0.1);

  // The same Places from a bug that had closed a loop would be taken at their word.
  const Agent trusting = trip.drive(team_mate_knowing(drifted_source, true));
  EXPECT_GT(std::abs(rad_to_deg(trusting.drift_estimate()) * 60.0), 5.0);
}

TEST(Agent, ATeamMateThatClosesItsLoopAfterTheArrivalStillGivesTheFirstEstimate) {
  // At source, bug was still on its first trip: nothing to learn. When bug's
  // crumbs then show it back home, its way from home to source is in the
  // frame they started in; this robot has not been back to either Place, so
  // its own way there is still the one its drift turned, and it takes the rate then.
  DriftingFirstTrip trip;
  const std::vector<NamedPlace> places{{"home", {0.0, 0.0}}, {"source", {20.0, 0.0}}};
  const std::vector<TrailPacket> bug_back_home{TrailPacket{"bug", 3, 80.0, places, {{"home", {30.0, 30.0}, 2.0, 80.0}}}};
  const Agent agent = trip.drive(team_mate_knowing({20.0, 0.0}, false), bug_back_home);
  EXPECT_NEAR(rad_to_deg(agent.drift_estimate()) * 60.0, 10.0, 0.3);
  EXPECT_EQ(agent.counters().drift_updates, 1u);
  const Place* source = agent.trail().place(*agent.events().find("source"));
  ASSERT_NE(source, nullptr);
  EXPECT_NEAR((source->location - Vec2{20.0, 0.0}).norm(), 0.0, 0.1);

  // Bug still on its first trip: the robot keeps its drifted frame.
  const Agent waiting = trip.drive(team_mate_knowing({20.0, 0.0}, false), team_mate_knowing({20.0, 0.0}, false));
  EXPECT_EQ(waiting.counters().drift_updates, 0u);
  EXPECT_GT(waiting.trail().place(*waiting.events().find("source"))->location.y(), 1.0);
}

TEST(Agent, LearnsNoDriftFromTeamMatesUnderThePessimisticPolicy) {
  // Pessimistic: frames are not assumed aligned, so the team's way says nothing.
  DriftingFirstTrip trip;
  trip.w.config.lost.policy = MergePolicy::pessimistic;
  EXPECT_EQ(trip.drive(team_mate_knowing({20.0, 0.0}, true)).drift_estimate(), 0.0);
}

namespace {
// A robot alone, whose odometric heading gains `drift` rad/s, shuttles truly
// straight between home and a source 20 m east: a leg, a half turn in place,
// the Event. `short_m` makes each return home stop that much shorter than
// the last (where in the Event's radius the trigger fell).
struct DriftingShuttle {
  OpenWorld w;
  double drift = deg_to_rad(6.0) / 60.0;
  double short_m = 0.0;
  double first_wait_s = 0.0;   // standing at source on the first leg (the drift goes on)
  std::function<void(int, const Agent&)> on_leg;   // after each leg's Event

  Agent shuttle(int legs) {
    Agent agent(w.config, 0.0);
    double now = 0.0, x = 0.0;
    auto step = [&](double ds, double turn, std::span<const std::string> events) {
      now += 0.1;
      StepInput in = w.input(now, 0.0);
      in.odometry = wheel_increment_for(ds, turn + drift * 0.1, w.config.wheel_base_m);
      in.events = events;
      agent.step(in);
    };
    for (int k = 0; k < legs; ++k) {
      const double to = k % 2 == 0 ? 20.0 : short_m * (k + 1) / 2;
      for (int i = 0; i < static_cast<int>(std::lround(std::abs(to - x) / 0.025)); ++i) step(0.025, 0.0, {});
      x = to;
      for (int i = 0; i < 20; ++i) step(0.0, std::numbers::pi / 20, {});
      if (k == 0)
        for (int i = 0; i < static_cast<int>(first_wait_s * 10); ++i) step(0.0, 0.0, {});
      const std::vector<std::string> events{k % 2 == 0 ? "source" : "home"};
      step(0.0, 0.0, events);
      if (on_leg) on_leg(k, agent);
    }
    return agent;
  }
};
}  // namespace

TEST(Agent, ClosingALoopAtHomeLearnsTheDriftAndPutsThePathRight) {
  // One shuttle out and back: the odometry says the robot came home metres
  // away from where it started. The rate that closes that loop, taken out of
  // the recorded path, is the drift; source and the robot move to where they are.
  DriftingShuttle s;
  const Agent agent = s.shuttle(2);
  EXPECT_NEAR(rad_to_deg(agent.drift_estimate()) * 60.0, 6.0, 0.2);
  EXPECT_EQ(agent.counters().drift_updates, 1u);
  EXPECT_NEAR(agent.pose().position.norm(), 0.0, 0.2);
  const Place* source = agent.trail().place(*agent.events().find("source"));
  EXPECT_NEAR((source->location - Vec2{20.0, 0.0}).norm(), 0.0, 0.3);

  // Without calibration the same drive comes home far from the start.
  DriftingShuttle off;
  off.w.config.lost.calibrate_drift = false;
  EXPECT_GT(off.shuttle(2).pose().position.norm(), 2.0);
}

TEST(Agent, ALoopThatClosesAtAWrongRateIsPutRightByTheNextOne) {
  // A first loop of half an hour (the robot waited at source) closes at
  // every 360 degrees per loop time: 6 deg/min and, among others, one near
  // -5.6. The next, short loop closes at 6 alone; the scan near the last
  // estimate finds nothing that closes both, so it looks everywhere.
  DriftingShuttle s;
  s.first_wait_s = 1800.0;
  std::vector<double> estimates;   // deg/min after each return home
  s.on_leg = [&](int k, const Agent& a) {
    if (k % 2 == 1) estimates.push_back(rad_to_deg(a.drift_estimate()) * 60.0);
  };
  s.shuttle(4);
  ASSERT_EQ(estimates.size(), 2u);
  EXPECT_LT(estimates[0], 0.0) << "the first loop alone should be ambiguous; this test needs a wrong first basin";
  EXPECT_NEAR(estimates[1], 6.0, 0.2);
}

TEST(Agent, ARevisitedPlaceIsTheMeanOfItsVisits) {
  // Drift-free, each return home stops 0.4 m shorter. Home is then the mean
  // of the visits (the start included), not the last one.
  DriftingShuttle s;
  s.drift = 0.0;
  s.short_m = 0.4;
  const Agent agent = s.shuttle(6);   // home at x = 0, 0.4, 0.8, 1.2
  const Place* home = agent.trail().place(*agent.events().find("home"));
  EXPECT_NEAR(home->location.x(), 0.6, 0.05);
  EXPECT_NEAR(agent.pose().position.x(), 1.2, 0.05);

  s.w.config.lost.place_mean_visits = 1;   // II-A.4: the last visit
  const Agent last = s.shuttle(6);
  EXPECT_NEAR(last.trail().place(*last.events().find("home"))->location.x(), 1.2, 0.05);
}

TEST(Agent, ReanchoringMovesOnlyWhatWasLaidAgainstTheOldPlaces) {
  // Drift-free, the robot comes home 2 m short of where it started: home
  // moves from x = 0 to 2 and re-anchoring maps the Trail through the
  // similarity that takes (0, 20) to (2, 20). Its crumbs of the first leg
  // (laid against the old home) move with it; those of the way back, laid
  // since source in the frame the robot stands in now, stay put: the newest
  // lies less than a crumb period's travel (1 m) behind the robot.
  DriftingShuttle s;
  s.drift = 0.0;
  s.short_m = 2.0;
  s.w.config.lost.calibrate_drift = false;   // re-anchoring alone
  double source_at = 0.0;
  s.on_leg = [&](int k, const Agent& a) {
    if (k == 0) source_at = a.trail().place(*a.events().find("source"))->stamp;
  };
  const Agent agent = s.shuttle(2);
  ASSERT_EQ(agent.counters().reanchors, 1u);
  EXPECT_NEAR(agent.trail().place(*agent.events().find("home"))->location.x(), 2.0, 1e-6);
  std::optional<Crumb> newest, first;
  agent.trail().for_each_crumb([&](const Crumb& c) {
    ASSERT_TRUE(c.own);
    if (!first) first = c;
    newest = c;
  });
  ASSERT_TRUE(first && newest);
  ASSERT_LT(first->t_created, source_at);
  ASSERT_GT(newest->t_created, source_at);
  const double robot_x = agent.pose().position.x();
  EXPECT_NEAR(robot_x, 2.0, 1e-6);
  EXPECT_GT(newest->location.x(), robot_x);
  EXPECT_LT(newest->location.x() - robot_x, 1.0) << "a crumb of the way back was moved";
  // The first leg's first crumb was laid 1 m out (4 s at 0.25 m/s): mapped, 2 + 0.9 x 1.
  EXPECT_NEAR(first->location.x(), 2.9, 1e-3);
}

TEST(Agent, BeforeItHasBeenThereTheGoalIsWhereTeamMatesSayThroughACommonPlace) {
  // A team-mate's home is at (5, 5) in its frame and its source 20 m east of
  // it: through home, which both know, source lies at (20, 0) in this
  // robot's frame. The explorer heads that way; it is not made a Place.
  // The team-mate has been home twice (its crumbs say so): its frame is calibrated.
  OpenWorld w;
  w.config.lost.explore_by_team_goal = true;
  const std::vector<NamedPlace> places{{"home", {5.0, 5.0}}, {"source", {25.0, 5.0}}};
  const TrailPacket first{"bug", 1, 0.1, places, {{"home", {6.0, 5.0}, 4.0, 0.1}}};
  const TrailPacket back_home{"bug", 2, 0.2, places, {{"home", {6.0, 5.0}, 1.0, 300.0}}};
  const std::vector<const TrailPacket*> received{&first, &back_home};
  Agent agent(w.config, 0.0);
  StepInput in = w.input(0.1, 0.0);
  in.received = received;
  agent.step(in);
  ASSERT_TRUE(agent.goal_estimate().has_value());
  EXPECT_NEAR((*agent.goal_estimate() - Vec2{20.0, 0.0}).norm(), 0.0, 1e-9);
  EXPECT_EQ(agent.trail().place(*agent.events().find("source")), nullptr);

  // Its first trail alone does not show a loop: its Places may be where its drift put them.
  Agent unsure(w.config, 0.0);
  StepInput once = w.input(0.1, 0.0);
  once.received = std::span(received).first(1);
  unsure.step(once);
  EXPECT_FALSE(unsure.goal_estimate().has_value());

  // Pessimistic: frames are not assumed aligned, so the team's word is not used.
  OpenWorld pessimistic;
  pessimistic.config.lost.explore_by_team_goal = true;
  pessimistic.config.lost.policy = MergePolicy::pessimistic;
  Agent careful(pessimistic.config, 0.0);
  StepInput again = pessimistic.input(0.1, 0.0);
  again.received = received;
  careful.step(again);
  EXPECT_FALSE(careful.goal_estimate().has_value());

  // Off (the default): no word from the team (and its crumbs here are all for home).
  OpenWorld off;
  Agent own_only(off.config, 0.0);
  StepInput third = off.input(0.1, 0.0);
  third.received = received;
  own_only.step(third);
  EXPECT_FALSE(own_only.goal_estimate().has_value());
}

TEST(Agent, BeforeItHasBeenThereTheExplorerHeadsForTheTeamsTrailToTheGoal) {
  // A team-mate whose home is at (5, 5) in its frame has laid a trail from
  // source; through home (optimistic, one common Place: translation) its
  // crumbs lie at (6, 8) and (12, 9) in this robot's frame. The explorer
  // heads for the nearer, not for the nearer crumb of another Event, and
  // not for the trail's far end.
  const std::vector<NamedPlace> places{{"home", {5.0, 5.0}}, {"source", {25.0, 5.0}}};
  const TrailPacket packet{"bug", 1, 0.1, places,
                           {{"source", {11.0, 13.0}, 30.0, 0.1}, {"source", {17.0, 14.0}, 10.0, 0.1},
                            {"home", {6.0, 6.0}, 5.0, 0.1}}};
  const std::vector<const TrailPacket*> received{&packet};
  const auto estimate_after = [&](const OpenWorld& w) {
    Agent agent(w.config, 0.0);
    StepInput in = w.input(0.1, 0.0);
    in.received = received;
    agent.step(in);
    return agent.goal_estimate();
  };
  OpenWorld on;
  const auto estimate = estimate_after(on);
  ASSERT_TRUE(estimate.has_value());
  EXPECT_NEAR((*estimate - Vec2{6.0, 8.0}).norm(), 0.0, 1e-9);

  OpenWorld off;
  off.config.lost.explore_to_team_trail = false;
  EXPECT_FALSE(estimate_after(off).has_value());

  OpenWorld pessimistic;   // one common Place combines nothing: no trail to head for
  pessimistic.config.lost.policy = MergePolicy::pessimistic;
  EXPECT_FALSE(estimate_after(pessimistic).has_value());

  // Once at source, the next goal is home, and its own Place for home comes first.
  Agent agent(on.config, 0.0);
  StepInput first = on.input(0.1, 0.0);
  first.received = received;
  agent.step(first);
  StepInput arrived = on.input(0.2, 0.0);
  const std::vector<std::string> at_source{"source"};
  arrived.events = at_source;
  agent.step(arrived);
  ASSERT_TRUE(agent.goal_estimate().has_value());
  EXPECT_NEAR(agent.goal_estimate()->norm(), 0.0, 1e-9);
}
