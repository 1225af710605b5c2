#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>
#include <memory>
#include <thread>

#include "lost/dds/convert.hpp"
#include "lost/dds/team_participant.hpp"
#include "lost/core/agent.hpp"

using namespace lost;
using namespace std::chrono_literals;

namespace {
// A writer and a reader participant in this process, on a domain of the test's own.
struct Pair {
  std::unique_ptr<dds::TeamParticipant> writer, reader;
  Pair(int domain, const std::string& profile, dds::Endpoints w, dds::Endpoints r) {
    dds::ParticipantConfig c{domain, "it-team", LOST_DDS_PROFILES, profile, "test", {}, {}};
    writer = std::make_unique<dds::TeamParticipant>(c, w);
    reader = std::make_unique<dds::TeamParticipant>(c, r);
  }
  bool matched(std::chrono::seconds limit = 10s) const {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < until) {
      if (writer->matched_trail_readers() > 0 && reader->matched_trail_writers() > 0) return true;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }
  // Takes the next trail within the limit.
  std::optional<msg::TrailMsg> next_trail(std::chrono::seconds limit = 5s) const {
    const auto until = std::chrono::steady_clock::now() + limit;
    msg::TrailMsg m;
    while (std::chrono::steady_clock::now() < until) {
      if (reader->take(m)) return m;
      reader->wait(100ms);
    }
    return std::nullopt;
  }
};

dds::Endpoints trail_writer() { dds::Endpoints e; e.trail_writer = true; return e; }
dds::Endpoints trail_reader() { dds::Endpoints e; e.trail_reader = true; return e; }

core::TrailPacket paper_trail(const std::string& robot) {
  return core::TrailPacket{robot, 7, 201.0, {{"home", {0.0, 0.0}}, {"source", {10.0, 5.0}}}, {{"home", {3.0, 4.0}, 20.0, 201.0}}};
}
}  // namespace

class TrailRoundTrip : public ::testing::TestWithParam<std::pair<const char*, int>> {};

TEST_P(TrailRoundTrip, ThroughLostTrail) {
  const auto [profile, domain] = GetParam();
  Pair pair(domain, profile, trail_writer(), trail_reader());
  ASSERT_TRUE(pair.matched()) << "no discovery on domain " << domain << " with " << profile;
  const core::TrailPacket sent = paper_trail("ant");
  // Best effort: a sample may be lost, so send until one arrives.
  std::optional<msg::TrailMsg> got;
  for (int i = 0; i < 20 && !got; ++i) {
    ASSERT_TRUE(pair.writer->write(dds::to_msg(sent)));
    got = pair.next_trail(1s);
  }
  ASSERT_TRUE(got);
  const core::TrailPacket back = dds::from_msg(*got);
  EXPECT_EQ(back.robot, "ant");
  EXPECT_EQ(back.seq, 7u);
  ASSERT_EQ(back.places.size(), 2u);
  EXPECT_EQ(back.places[1].event, "source");
  EXPECT_EQ(back.places[1].location, core::Vec2(10.0, 5.0));
  ASSERT_EQ(back.crumbs.size(), 1u);
  EXPECT_EQ(back.crumbs[0].location, core::Vec2(3.0, 4.0));
  EXPECT_DOUBLE_EQ(back.crumbs[0].d, 20.0);
  EXPECT_DOUBLE_EQ(back.crumbs[0].t, 201.0);
}

INSTANTIATE_TEST_SUITE_P(EachParticipantProfile, TrailRoundTrip,
                         ::testing::Values(std::pair{"lost_participant_local", 61}, std::pair{"lost_participant_shm", 62}),
                         [](const auto& param_info) { return std::string(param_info.param.first); });

TEST(HostileTrails, AreRejectedCountedAndLeaveTheTrailAsItWas) {
  Pair pair(63, "lost_participant_local", trail_writer(), trail_reader());
  ASSERT_TRUE(pair.matched());
  core::AgentConfig config;
  config.name = "bug";
  config.task = {"source", "home"};
  config.start_event = "home";
  core::Agent receiver(config, 0.0);
  {
    // The receiver drives 5 m and experiences the source: it knows two Places,
    // so a sender's Places can be checked for a degenerate baseline.
    std::vector<float> open(361, 8.0f);
    core::StepInput in;
    in.scan = core::ScanView{-1.5707963, 0.0087266, 8.0, open};
    in.odometry = {0.05, 0.05};
    for (int i = 1; i <= 100; ++i) {
      in.now = 0.1 * i;
      receiver.step(in);
    }
    const std::vector<std::string> source{"source"};
    in.events = source;
    in.now = 10.1;
    receiver.step(in);
    ASSERT_EQ(receiver.trail().places().size(), 2u);
  }

  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::pair<core::TrailPacket, core::Reject>> hostile;
  auto spoil = [&](core::Reject why, auto&& f) {
    core::TrailPacket p = paper_trail("mallory");
    f(p);
    hostile.emplace_back(p, why);
  };
  spoil(core::Reject::non_finite, [&](core::TrailPacket& p) { p.crumbs[0].location.x() = nan; });
  spoil(core::Reject::negative_distance, [](core::TrailPacket& p) { p.crumbs[0].d = -5.0; });
  spoil(core::Reject::unknown_event, [](core::TrailPacket& p) { p.crumbs[0].event = "dock"; });
  spoil(core::Reject::bad_sender, [](core::TrailPacket& p) { p.robot.clear(); });
  spoil(core::Reject::duplicate_place, [](core::TrailPacket& p) { p.places[1].event = "home"; });
  spoil(core::Reject::out_of_range, [](core::TrailPacket& p) { p.crumbs[0].location.y() = 1e9; });
  spoil(core::Reject::degenerate_places, [](core::TrailPacket& p) { p.places[1].location = {0.5, 0.2}; });

  const std::size_t crumbs_before = receiver.trail().crumb_count();
  const auto places_before = receiver.trail().places().size();
  const core::Vec2 source_before = receiver.trail().places()[0].location;
  for (const auto& [packet, why] : hostile) {
    std::optional<msg::TrailMsg> got;
    for (int i = 0; i < 20 && !got; ++i) {
      ASSERT_TRUE(pair.writer->write(dds::to_msg(packet)));
      got = pair.next_trail(1s);
    }
    ASSERT_TRUE(got) << core::to_string(why);
    receiver.receive(dds::from_msg(*got), 1.0);
    EXPECT_GE(receiver.counters().rejected[static_cast<std::size_t>(why)], 1u) << core::to_string(why);
    while (pair.reader->take(*got)) {}   // a resend may still be in flight
  }
  // Oversize: 40 crumbs against the type's bound of 16. Either the writer
  // refuses to send it, or it arrives and is rejected as too_many_crumbs.
  core::TrailPacket oversize = paper_trail("mallory");
  oversize.crumbs.resize(40, oversize.crumbs[0]);
  bool sent = false;
  try {
    sent = pair.writer->write(dds::to_msg(oversize));
  } catch (const std::exception&) {
    sent = false;
  }
  std::printf("oversize trail: %s\n", sent ? "sent by the writer" : "refused by the writer");
  if (sent) {
    if (auto got = pair.next_trail(2s)) {
      std::printf("oversize trail arrived: %zu crumbs\n", got->crumbs().size());
      receiver.receive(dds::from_msg(*got), 2.0);
      EXPECT_GE(receiver.counters().rejected[static_cast<std::size_t>(core::Reject::too_many_crumbs)], 1u);
    }
  }
  EXPECT_EQ(receiver.trail().crumb_count(), crumbs_before);
  EXPECT_EQ(receiver.counters().trails_merged, 0u);
  EXPECT_EQ(receiver.trail().places().size(), places_before);   // its own Places only, unmoved
  EXPECT_EQ(receiver.trail().places()[0].location, source_before);
}

// A DDS instance is the robot's name, whoever writes it: an intruder's
// trails naming bug share bug's instance in the reader's history. bug's own
// trail, written first, must still be taken (and known as bug's) after 20
// forgeries land before the reader takes anything; at the depth of 1 it had,
// the last forgery replaced it.
TEST(HostileTrails, AMembersTrailOutlivesForgeriesOfItsNameBeforeTheTake) {
  constexpr int kDomain = 97;
  const auto config = [](const char* name) {
    return dds::ParticipantConfig{kDomain, "it-team", LOST_DDS_PROFILES, "lost_participant_local", name, {}, {}};
  };
  dds::TeamParticipant bug(config("bug"), trail_writer());
  dds::TeamParticipant mallory(config("mallory"), trail_writer());
  dds::TeamParticipant ant(config("ant"), trail_reader());
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (ant.matched_trail_writers() < 2 && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(20ms);
  ASSERT_EQ(ant.matched_trail_writers(), 2) << "no discovery on domain " << kDomain;
  std::this_thread::sleep_for(300ms);   // both writers' partitions are known to the reader

  ASSERT_TRUE(bug.write(dds::to_msg(paper_trail("bug"))));
  std::this_thread::sleep_for(100ms);
  core::TrailPacket lure = paper_trail("bug");
  lure.crumbs[0].d = 0.0;
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(mallory.write(dds::to_msg(lure)));
  std::this_thread::sleep_for(500ms);   // everything has landed; nothing is taken yet

  int own = 0, forged = 0;
  msg::TrailMsg m;
  bool by_its_robot = false;
  while (ant.take(m, &by_its_robot)) ++(by_its_robot ? own : forged);
  EXPECT_EQ(own, 1) << "bug's own trail was replaced by forgeries of its name";
  EXPECT_GE(forged, 1);
}

TEST(TripHistory, ALateReaderGetsEveryTripBack) {
  // lost/trip is reliable and transient-local: a monitor that starts late still gets the trips.
  dds::Endpoints w;
  w.trip_writer = true;
  dds::ParticipantConfig c{64, "it-team", LOST_DDS_PROFILES, "lost_participant_local", "agent", {}, {}};
  dds::TeamParticipant writer(c, w);
  for (std::uint32_t i = 0; i < 5; ++i)
    ASSERT_TRUE(writer.write(dds::to_msg(report::TripRow{"ant", i, "home", "source", 10.0 * i, 10.0 * i + 9, 31.0})));
  dds::Endpoints r;
  r.trip_reader = true;
  dds::TeamParticipant late(c, r);
  std::vector<std::uint32_t> indices;
  const auto until = std::chrono::steady_clock::now() + 10s;
  msg::TripEvent m;
  while (indices.size() < 5 && std::chrono::steady_clock::now() < until) {
    while (late.take(m)) indices.push_back(m.index());
    late.wait(100ms);
  }
  EXPECT_EQ(indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
}

TEST(TeamParticipant, BadProfilesFailWithAMessage) {
  dds::ParticipantConfig c{65, "it-team", "/nonexistent/profiles.xml", "lost_participant_local", "x", {}, {}};
  try {
    dds::TeamParticipant p(c, trail_writer());
    FAIL() << "constructed with a missing profiles file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/profiles.xml"), std::string::npos) << e.what();
  }
  dds::ParticipantConfig bad_profile{65, "it-team", LOST_DDS_PROFILES, "no_such_profile", "x", {}, {}};
  EXPECT_THROW(dds::TeamParticipant(bad_profile, trail_writer()), std::runtime_error);
}
