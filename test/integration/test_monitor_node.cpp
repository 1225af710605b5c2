#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

#include "../unit/temp_dir.hpp"
#include "lost/dds/convert.hpp"
#include "lost/monitor/monitor_node.hpp"

using namespace lost;
using namespace std::chrono_literals;

namespace {
// A MonitorNode running in a thread for a bounded time, and a tool
// participant that plays the team.
struct MonitorScene {
  test::TempDir dir;
  monitor::MonitorConfig config;
  std::unique_ptr<dds::TeamParticipant> team;   // publishes as ant
  explicit MonitorScene(int domain) {
    config.domain = domain;
    config.team = "monitor-it";
    config.profiles = LOST_DDS_PROFILES;
    config.participant_profile = "lost_participant_local";
    config.out_dir = dir.path / "out";
    config.events = {"home", "source"};
    dds::Endpoints e;
    e.trail_writer = e.trip_writer = e.status_writer = true;
    team = std::make_unique<dds::TeamParticipant>(
        dds::ParticipantConfig{domain, "monitor-it", LOST_DDS_PROFILES, "lost_participant_local", "ant", {}, {}}, e);
  }
  // Runs the monitor for `seconds` of wall time; returns its counters.
  monitor::MonitorCounters run_monitor(double seconds) {
    config.duration_s = seconds;
    monitor::MonitorNode node(config);
    node.run();
    return node.counters();
  }
};
report::TripRow trip(std::uint32_t i) { return {"ant", i, "home", "source", 10.0 * i, 10.0 * i + 8.0, 2.0}; }
}  // namespace

// The trips are written before the monitor starts: transient-local history
// brings them to it. Hostile samples are counted by reason and never logged.
TEST(MonitorNode, LogsTheTeamAndRejectsHostileSamples) {
  MonitorScene s(68);
  for (std::uint32_t i = 0; i < 3; ++i) ASSERT_TRUE(s.team->write(dds::to_msg(trip(i))));
  auto nan_trip = trip(9);
  nan_trip.end_s = std::nan("");
  ASSERT_TRUE(s.team->write(dds::to_msg(nan_trip)));
  dds::Endpoints trips_only;
  trips_only.trip_writer = true;
  dds::TeamParticipant eve(dds::ParticipantConfig{68, "monitor-it", LOST_DDS_PROFILES, "lost_participant_local", "eve", {}, {}},
                           trips_only);
  auto forged_trip = trip(4);
  forged_trip.robot = "bug";   // eve's writer, bug's name
  ASSERT_TRUE(eve.write(dds::to_msg(forged_trip)));

  std::atomic<bool> monitor_done{false};
  std::thread traffic([&] {   // trails and statuses for as long as the monitor runs
    for (int k = 0; !monitor_done; ++k) {
      core::TrailPacket p{"ant", static_cast<std::uint32_t>(k), 1.0 * k, {{"home", {0, 0}}},
                          {{"home", {0.5 * k, 0}, 4.0, 1.0 * k}}};
      s.team->write(dds::to_msg(p));
      p.crumbs[0].location = {std::nan(""), 0.0};
      s.team->write(dds::to_msg(p));
      p.crumbs[0].location = {1.0, 0.0};
      p.robot = "bug";   // ant's writer, bug's name
      s.team->write(dds::to_msg(p));
      msg::AgentStatus st;
      st.robot("ant");
      st.stamp(1.0 * k);
      st.state("navigate");
      s.team->write(st);
      std::this_thread::sleep_for(100ms);
    }
  });
  const auto counters = s.run_monitor(8.0);   // long enough for discovery on a loaded machine
  monitor_done = true;
  traffic.join();
  EXPECT_EQ(counters.trips_written, 3u);
  EXPECT_EQ(counters.rejected.at("trip/non_finite"), 1u);
  EXPECT_GE(counters.rejected.at("trail/non_finite"), 5u);
  EXPECT_EQ(counters.rejected.at("trip/forged_sender"), 1u) << "a trip of bug from eve's writer";
  EXPECT_GE(counters.rejected.at("trail/forged_sender"), 5u);
  EXPECT_GE(counters.crumbs, 5u);
  EXPECT_GE(counters.statuses, 5u);
  std::ifstream in(s.config.out_dir / "trips.csv");
  std::string line;
  std::size_t lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 1u + 3u);

  // A second monitor on the same folder is sent the history again and writes nothing twice.
  const auto again = s.run_monitor(8.0);
  EXPECT_EQ(again.trips_written, 0u);
  EXPECT_EQ(again.trips_duplicate, 3u);
}

// Readers keep every robot of a large team apart: Fast DDS's default reader
// limit of 10 instances would drop the eleventh robot's trips and trails.
TEST(MonitorNode, TakesTheTripsOfMoreRobotsThanTheDefaultInstanceLimit) {
  MonitorScene s(67);
  std::vector<std::unique_ptr<dds::TeamParticipant>> robots;
  dds::Endpoints e;
  e.trip_writer = e.status_writer = true;
  for (int r = 0; r < 14; ++r) {
    robots.push_back(std::make_unique<dds::TeamParticipant>(
        dds::ParticipantConfig{67, "monitor-it", LOST_DDS_PROFILES, "lost_participant_local", "r" + std::to_string(r), {}, {}}, e));
    auto t = trip(0);
    t.robot = "r" + std::to_string(r);
    ASSERT_TRUE(robots.back()->write(dds::to_msg(t)));
    msg::AgentStatus st;
    st.robot(t.robot);
    ASSERT_TRUE(robots.back()->write(st));
    t.index = 1;
    t.robot = "r" + std::to_string(r) + ",bad";   // a second instance from one writer: refused at the writer
    EXPECT_FALSE(robots.back()->write(dds::to_msg(t)));
  }
  const auto counters = s.run_monitor(8.0);
  EXPECT_EQ(counters.trips_written, 14u);
  EXPECT_EQ(counters.statuses, 14u);
}

TEST(MonitorNode, AForeignLogFolderIsAnErrorNamingTheFile) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path / "out");
  dir.write("out/trips.csv", "something,else\n");
  monitor::MonitorConfig config;
  config.domain = 69;
  config.profiles = LOST_DDS_PROFILES;
  config.participant_profile = "lost_participant_local";
  config.out_dir = dir.path / "out";
  try {
    monitor::MonitorNode node(config);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("trips.csv"), std::string::npos) << e.what();
  }
}
