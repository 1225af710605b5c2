#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "lost/agent/agent_node.hpp"
#include "lost/dds/convert.hpp"

using namespace lost;
using namespace std::chrono_literals;

namespace {
// An AgentNode running in a thread at time scale 20, and a tool participant
// (publishing as mallory) on the same domain and team that talks to it.
struct RunningAgent {
  agent::AgentFileConfig config;
  std::unique_ptr<agent::AgentNode> node;
  std::unique_ptr<dds::TeamParticipant> tool;
  std::thread thread;

  explicit RunningAgent(int domain) {
    config.name = "ant";
    config.team = "node-test";
    config.domain = domain;
    config.scenario = LOST_DEPLOY_DIR "/scenarios/office.yaml";
    config.robot = "ant";
    config.time_scale = 20.0;
    config.profiles = LOST_DEPLOY_DIR "/dds/profiles.xml";
    config.participant_profile = "lost_participant_local";
    node = std::make_unique<agent::AgentNode>(config);
    dds::Endpoints e;
    e.event_writer = e.trail_writer = e.trip_reader = e.status_reader = true;
    tool = std::make_unique<dds::TeamParticipant>(
        dds::ParticipantConfig{domain, "node-test", config.profiles.string(), "lost_participant_local", "mallory", {}, {}}, e);
    thread = std::thread([this] { node->run(); });
  }
  ~RunningAgent() {
    node->stop();
    thread.join();
  }
  template <class T, class Pred>
  std::optional<T> wait_for(Pred pred, std::chrono::seconds limit) {
    const auto until = std::chrono::steady_clock::now() + limit;
    T m;
    while (std::chrono::steady_clock::now() < until) {
      while (tool->take(m))
        if (pred(m)) return m;
      tool->wait(100ms);
    }
    return std::nullopt;
  }
};
}  // namespace

// A status predicate: at least `count` trails rejected for `reason`.
auto rejected_at_least(const std::string& reason, std::uint32_t count) {
  return [=](const msg::AgentStatus& s) {
    for (const auto& r : s.rejected())
      if (r.reason().to_string() == reason && r.count() >= count) return true;
    return false;
  };
}

// Only an operator's Events move the task: the same Event from mallory, a
// member that is not one of ant's operators, is refused and counted.
TEST(AgentNode, AnEventFromAnOperatorCompletesATripPublishedOnLostTrip) {
  RunningAgent a(66);
  dds::Endpoints e;
  e.event_writer = true;
  dds::TeamParticipant ctl(
      dds::ParticipantConfig{66, "node-test", a.config.profiles.string(), "lost_participant_local", "lost-ctl", {}, {}}, e);
  std::this_thread::sleep_for(1s);   // discovery
  msg::TaskEvent give;
  give.robot("ant");
  give.event("source");
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(a.tool->write(give));
  const auto refused = a.wait_for<msg::AgentStatus>(rejected_at_least("not_an_operator", 5), 15s);
  ASSERT_TRUE(refused) << "no status counting mallory's Events as not_an_operator";
  EXPECT_EQ(refused->trips(), 0u);
  EXPECT_EQ(refused->outside_event().to_string(), "");
  // An Event addressed to another robot is not this one's: no trip.
  give.robot("bug");
  ASSERT_TRUE(ctl.write(give));
  EXPECT_FALSE(a.wait_for<msg::TripEvent>([](const msg::TripEvent&) { return true; }, 2s));
  // The operator gives ant resource: its goal (source) is experienced and a trip ends.
  give.robot("ant");
  std::optional<msg::TripEvent> trip;
  for (int i = 0; i < 10 && !trip; ++i) {
    ASSERT_TRUE(ctl.write(give));
    trip = a.wait_for<msg::TripEvent>([](const msg::TripEvent& t) { return t.robot().to_string() == "ant"; }, 1s);
  }
  ASSERT_TRUE(trip);
  EXPECT_EQ(trip->index(), 0u);
  EXPECT_EQ(trip->from_event().to_string(), "home");
  EXPECT_EQ(trip->to_event().to_string(), "source");
}

TEST(AgentNode, PublishesStatusThrottlesAFloodingSenderAndDropsAForgedOne) {
  RunningAgent a(67);
  std::this_thread::sleep_for(1s);
  // One sender at 1 kHz for 2 s of wall time (40 s of robot time), against a
  // limit of 2 a robot second. lost/trail keeps the last sample per sender, so
  // DDS already collapses what the reader does not take in time; what the
  // reader does take beyond the rate is throttled and counted.
  core::TrailPacket flood{"mallory", 0, 0.0, {{"home", {0.0, 0.0}}}, {{"home", {1.0, 0.0}, 2.0, 0.0}}};
  const double flood_start = a.node->robot_time();
  for (std::uint32_t i = 0; i < 2000; ++i) {
    flood.seq = i;
    a.tool->write(dds::to_msg(flood));
    std::this_thread::sleep_for(1ms);
  }
  auto status = a.wait_for<msg::AgentStatus>(rejected_at_least("throttled", 20), 15s);
  ASSERT_TRUE(status) << "no status showing the flood throttled";
  // mallory's writer sending bug's trail: rejected as forged before the Agent.
  flood.robot = "bug";
  for (int i = 0; i < 5; ++i) {
    a.tool->write(dds::to_msg(flood));
    std::this_thread::sleep_for(200ms);   // within the rate: none throttled
  }
  const auto forged = a.wait_for<msg::AgentStatus>(rejected_at_least("forged_sender", 1), 15s);
  ASSERT_TRUE(forged) << "no status counting bug's forged trail";
  EXPECT_EQ(status->robot().to_string(), "ant");
  EXPECT_EQ(status->goal().to_string(), "source");
  EXPECT_GE(status->places().size(), 1u);
  EXPECT_GE(status->trails_received(), 1u);
  // At most a burst of 5 plus the rate of 2 per robot second since the flood
  // began reached the Agent (one more for a token refilled within the step),
  // over the robot time that really passed, however loaded the machine.
  const double window_s = status->stamp() - flood_start;
  EXPECT_LE(status->trails_received(), 5.0 + 2.0 * window_s + 1.0) << "over " << window_s << " s of robot time";
}

TEST(AgentNode, AMissingScenarioFailsWithTheFileName) {
  agent::AgentFileConfig c;
  c.name = "ant";
  c.scenario = "/nonexistent/scenario.yaml";
  try {
    agent::AgentNode node(c);
    FAIL() << "constructed without a scenario";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scenario.yaml"), std::string::npos) << e.what();
  }
}
