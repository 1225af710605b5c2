// lost-ctl: the operator's tool.
//
// Common options: --domain N, --team NAME, --profiles FILE, --participant-profile NAME,
// --discovery-server IPV4:PORT, --wait D.
//   lost-ctl [OPTIONS] event ROBOT EVENT
//       gives ROBOT the Event (for bodies whose Events come from outside)
//   lost-ctl [OPTIONS] status
//       prints every agent's last status once
//
// Exit 0 on success; 1 when nobody answered; 2 on bad arguments (one line).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <map>
#include <thread>

#include "lost/common/cli.hpp"
#include "lost/common/log.hpp"
#include "lost/core/events.hpp"
#include "lost/core/units.hpp"
#include "lost/dds/convert.hpp"
#include "lost/dds/interfaces.hpp"
#include "lost/dds/team_participant.hpp"

namespace {

int fail(const std::string& message) { return lost::common::usage_error("lost-ctl", message); }

using Clock = std::chrono::steady_clock;

int send_event(const lost::dds::ParticipantConfig& pc, const std::string& robot, const std::string& event,
               double wait_s) {
  lost::dds::Endpoints e;
  e.event_writer = true;
  lost::dds::TeamParticipant p(pc, e);
  // lost/event is reliable and volatile: only readers matched at write time get it.
  const auto deadline = Clock::now() + std::chrono::duration<double>(wait_s);
  while (p.matched_event_readers() == 0 && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (p.matched_event_readers() == 0) {
    std::fprintf(stderr, "lost-ctl: no agent listens on lost/event (domain %d, team %s)\n", pc.domain, pc.team.c_str());
    return 1;
  }
  lost::msg::TaskEvent m;
  m.robot(robot);
  m.event(event);
  if (!p.write(m) || !p.wait_acknowledged(std::chrono::seconds(5))) {
    std::fprintf(stderr, "lost-ctl: the Event was not acknowledged\n");
    return 1;
  }
  std::printf("sent %s to %s (%d agents listening)\n", event.c_str(), robot.c_str(), p.matched_event_readers());
  return 0;
}

int print_status(const lost::dds::ParticipantConfig& pc, double wait_s) {
  lost::dds::Endpoints e;
  e.status_reader = true;
  lost::dds::TeamParticipant p(pc, e);
  std::map<std::string, lost::core::report::StatusRow> latest;
  const auto deadline = Clock::now() + std::chrono::duration<double>(wait_s);
  lost::msg::AgentStatus m;
  while (Clock::now() < deadline) {
    p.wait(std::chrono::milliseconds(100));
    while (p.take(m)) {
      auto row = lost::dds::from_msg(m);
      if (!lost::core::is_plain_name(row.robot)) continue;
      latest[row.robot] = std::move(row);
    }
  }
  if (latest.empty()) {
    std::fprintf(stderr, "lost-ctl: no agent status on domain %d, team %s within %.1f s\n", pc.domain, pc.team.c_str(),
                 wait_s);
    return 1;
  }
  std::printf("%-16s %10s  %-10s %-10s %6s %9s %8s %8s %8s %8s\n", "robot", "time(s)", "state", "goal", "trips",
              "dist(m)", "sent", "received", "merged", "rejected");
  for (const auto& [name, s] : latest)
    std::printf("%-16s %10.1f  %-10s %-10s %6llu %9.1f %8llu %8llu %8llu %8llu\n", name.c_str(), s.stamp_s,
                s.state.c_str(), s.goal.c_str(), static_cast<unsigned long long>(s.trips), s.distance_m,
                static_cast<unsigned long long>(s.trails_sent), static_cast<unsigned long long>(s.trails_received),
                static_cast<unsigned long long>(s.trails_merged), static_cast<unsigned long long>(s.rejected));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lost-ctl: operator tool for a LOST team"};
  app.require_subcommand(1);
  lost::dds::ParticipantConfig pc;
  pc.name = "lost-ctl";
  std::string wait = "2s";
  app.add_option("--domain", pc.domain, "DDS domain id")->check(CLI::Range(0, 232))->capture_default_str();
  app.add_option("--team", pc.team, "the team (DDS partition)")->capture_default_str();
  app.add_option("--profiles", pc.profiles_file, "Fast DDS XML profiles (default: FASTRTPS_DEFAULT_PROFILES_FILE)");
  app.add_option("--discovery-server", pc.discovery_server, "IPV4:PORT of a Fast DDS discovery server");
  app.add_option("--participant-profile", pc.participant_profile, "participant profile")->capture_default_str();
  app.add_option("--interfaces", pc.interfaces, "only these network interfaces, by name or IPv4 address (wlan0,10.0.0.5)")
      ->delimiter(',')
      ->check(lost::common::validator_from(lost::dds::is_interface_entry, "an interface name or an IPv4 address"));
  app.add_option("--wait", wait, "how long to wait for agents (discovery and answers)")->capture_default_str();
  std::string robot, event;
  auto* ev = app.add_subcommand("event", "give a robot an Event from outside");
  ev->add_option("ROBOT", robot, "the robot's name")->required();
  ev->add_option("EVENT", event, "the Event, e.g. home or source")->required();
  auto* st = app.add_subcommand("status", "print every agent's last status once");
  if (const auto exit_code = lost::common::parse_command_line(app, argc, argv, "lost-ctl")) return *exit_code;
  const auto wait_s = lost::core::parse_duration(wait);
  if (!wait_s) return fail("--wait: " + wait_s.error().message);
  if (*ev) {
    if (!lost::core::is_plain_name(robot)) return fail("ROBOT '" + robot + "': 1 to 32 letters, digits, '_', '-' or '.'");
    if (!lost::core::is_plain_name(event)) return fail("EVENT '" + event + "': 1 to 32 letters, digits, '_', '-' or '.'");
  }
  lost::common::setup_logging("lost-ctl", spdlog::level::warn);
  try {
    if (*ev) return send_event(pc, robot, event, *wait_s);
    if (*st) return print_status(pc, *wait_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lost-ctl: %s\n", e.what());
    return 1;
  }
  return 2;
}
