// A team member in a process of its own, for test_static_discovery: one
// participant on the static-discovery profile that writes a trail naming
// itself every 50 ms until it is killed or SECONDS pass. Fast DDS 2.9 is
// clean with one such participant per process (as lost-agent runs), not
// with several (docs/experiments.md, "Static endpoint discovery").
//   static_peer PROFILES DOMAIN TEAM NAME SECONDS
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>

#include "lost/dds/convert.hpp"
#include "lost/dds/team_participant.hpp"

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: static_peer PROFILES DOMAIN TEAM NAME SECONDS\n");
    return 2;
  }
  try {
    const std::string name = argv[4];
    lost::dds::Endpoints e;
    e.trail_writer = true;
    lost::dds::TeamParticipant member(
        lost::dds::ParticipantConfig{std::stoi(argv[2]), argv[3], argv[1], "lost_participant_local_static", name, {}, {}}, e);
    const lost::core::TrailPacket trail{name, 1, 10.0, {{"home", {0.0, 0.0}}, {"source", {10.0, 5.0}}},
                                        {{"home", {3.0, 4.0}, 20.0, 10.0}}};
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(std::stoi(argv[5]));
    while (std::chrono::steady_clock::now() < until) {
      member.write(lost::dds::to_msg(trail));
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "static_peer: %s\n", e.what());
    return 1;
  }
  return 0;
}
