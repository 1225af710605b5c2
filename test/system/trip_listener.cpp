// A test subscriber: prints every TripEvent on lost/trip, one line each
// ("robot index from to end_s"), flushed, for --seconds of wall time.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>

#include "lost/dds/team_participant.hpp"

int main(int argc, char** argv) {
  CLI::App app{"trip_listener: print lost/trip"};
  int domain = 0;
  double seconds = 60;
  std::string team = "lost", profiles, participant_profile = "lost_participant_local";
  app.add_option("--domain", domain)->required();
  app.add_option("--team", team);
  app.add_option("--profiles", profiles);
  app.add_option("--seconds", seconds);
  app.add_option("--participant-profile", participant_profile);
  CLI11_PARSE(app, argc, argv);
  lost::dds::Endpoints e;
  e.trip_reader = true;
  lost::dds::TeamParticipant p({domain, team, profiles, participant_profile, "trip_listener", {}, {}}, e);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  lost::msg::TripEvent t;
  while (std::chrono::steady_clock::now() < until) {
    p.wait(std::chrono::milliseconds(100));
    while (p.take(t)) {
      std::printf("%s %u %s %s %.1f\n", t.robot().c_str(), t.index(), t.from_event().c_str(), t.to_event().c_str(), t.end());
      std::fflush(stdout);
    }
  }
  return 0;
}
