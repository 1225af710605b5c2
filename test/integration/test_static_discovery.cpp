// Static endpoint discovery (dds/static_discovery.hpp) between processes:
// this test's process holds one participant, and each team-mate is a
// static_peer process, as every lost-agent is. Domain 98.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <string>

#include "lost/dds/profiles.hpp"
#include "lost/dds/team_participant.hpp"

extern char** environ;

using namespace lost;
using namespace std::chrono_literals;

namespace {
constexpr int kDomain = 98;
constexpr const char* kProfile = "lost_participant_local_static";

// A static_peer process that writes trails naming itself; killed when the peer goes.
struct Peer {
  pid_t pid = -1;
  Peer(const char* team, const char* name) {
    const std::string domain = std::to_string(kDomain);
    char* argv[] = {const_cast<char*>(LOST_STATIC_PEER), const_cast<char*>(LOST_DDS_PROFILES),
                    const_cast<char*>(domain.c_str()), const_cast<char*>(team), const_cast<char*>(name),
                    const_cast<char*>("60"), nullptr};
    if (posix_spawn(&pid, LOST_STATIC_PEER, nullptr, nullptr, argv, environ) != 0) pid = -1;
  }
  ~Peer() {
    if (pid <= 0) return;
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
  }
};

dds::Endpoints trail_reader() {
  dds::Endpoints e;
  e.trail_reader = true;
  return e;
}
}  // namespace

// Static discovery describes every remote writer as TEAM/*, so what a writer
// publishes as is its participant's announced member tag. A writer of
// another team that names the same robot is matched (no partition keeps
// teams apart) but is never taken as that robot's.
TEST(StaticDiscovery, AWriterPublishesAsItsParticipantsMemberAndNoOther) {
  Peer bug("it-team", "bug");
  Peer impostor("other-team", "bug");
  ASSERT_GT(bug.pid, 0) << "cannot start " << LOST_STATIC_PEER;
  ASSERT_GT(impostor.pid, 0);
  dds::TeamParticipant ant(dds::ParticipantConfig{kDomain, "it-team", LOST_DDS_PROFILES, kProfile, "ant", {}, {}},
                           trail_reader());
  int own = 0, forged = 0;
  msg::TrailMsg m;
  bool by_its_robot = false;
  const auto until = std::chrono::steady_clock::now() + 20s;
  while ((own == 0 || forged == 0) && std::chrono::steady_clock::now() < until) {
    ant.wait(100ms);
    while (ant.take(m, &by_its_robot)) {
      ASSERT_EQ(m.robot(), "bug");
      ++(by_its_robot ? own : forged);
    }
  }
  EXPECT_EQ(ant.matched_trail_writers(), 2) << "static discovery on domain " << kDomain << " matched not both writers";
  EXPECT_GE(own, 1) << "bug's trail was not known as bug's";
  EXPECT_GE(forged, 1) << "no trail of the other team arrived, so the check was not exercised";
}

TEST(StaticDiscovery, RefusesSecurityAndADiscoveryServer) {
  dds::ParticipantConfig c{kDomain, "it-team", LOST_DDS_PROFILES, kProfile, "ant", "127.0.0.1:11811", {}};
  try {
    dds::TeamParticipant p(c, trail_reader());
    FAIL() << "static discovery with a discovery server was accepted";
  } catch (const dds::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("static endpoint discovery"), std::string::npos) << e.what();
  }
}
