#include <gtest/gtest.h>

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
}

TEST(Agent, StartsAtHomePlaceAndSeeksTheFirstGoal) {
  OpenWorld w;
  Agent agent(w.config, 0.0);
  ASSERT_EQ(agent.trail().places().size(), 1u);
  EXPECT_EQ(agent.events().name(agent.trail().places()[0].event), "home");
  EXPECT_EQ(agent.events().name(agent.task().goal()), "source");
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
// not turn at all), while the crumb stays within the read radius and out of reach.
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
      agent.step(w.input(t, ds));
    }
  }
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
