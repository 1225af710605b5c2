// lost-ctl: the operator's tool.
//
// Common options: --domain N, --team NAME, --profiles FILE, --participant-profile NAME,
// --discovery-server IPV4:PORT, or --run DIR (a lost-team run's folder) for all of them; --wait D.
//   lost-ctl [OPTIONS] event ROBOT EVENT
//       gives ROBOT the Event (for bodies whose Events come from outside)
//   lost-ctl [OPTIONS] status
//       prints every agent's last status once
//
// Exit 0 on success; 1 when nobody answered; 2 on bad arguments, profiles, a
// robot nobody heard or an Event outside its task (one line).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cstdio>
#include <map>
#include <thread>

#include "lost/common/cli.hpp"
#include "lost/common/log.hpp"
#include "lost/core/events.hpp"
#include "lost/core/units.hpp"
#include "lost/dds/convert.hpp"
#include "lost/dds/interfaces.hpp"
#include "lost/dds/profiles.hpp"
#include "lost/dds/run_folder.hpp"
#include "lost/dds/team_participant.hpp"

namespace {

int fail(const std::string& message) { return lost::common::usage_error("lost-ctl", message); }

using Clock = std::chrono::steady_clock;

// Every agent's latest status heard within `wait_s`, or until `enough` says so.
std::map<std::string, lost::report::StatusRow> hear_statuses(
    lost::dds::TeamParticipant& p, double wait_s,
    const std::function<bool(const std::map<std::string, lost::report::StatusRow>&)>& enough) {
  std::map<std::string, lost::report::StatusRow> latest;
  const auto deadline = Clock::now() + std::chrono::duration<double>(wait_s);
  lost::msg::AgentStatus m;
  bool by_its_robot = false;
  while (Clock::now() < deadline && !enough(latest)) {
    p.wait(std::chrono::milliseconds(50));
    while (p.take(m, &by_its_robot)) {
      auto row = lost::dds::from_msg(m);
      if (!lost::core::is_plain_name(row.robot) || !by_its_robot) continue;   // not the member that wrote it
      latest[row.robot] = std::move(row);
    }
  }
  return latest;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

int send_event(const lost::dds::ParticipantConfig& pc, const std::string& robot, const std::string& event,
               double wait_s, bool force) {
  lost::dds::Endpoints e;
  e.event_writer = e.status_reader = true;
  lost::dds::TeamParticipant p(pc, e);
  // Which robots there are, and their tasks: their statuses (reliable,
  // transient-local: each arrives as soon as its agent is discovered).
  const auto heard = hear_statuses(p, wait_s, [&](const auto& latest) { return latest.count(robot) > 0; });
  std::vector<std::string> names;
  for (const auto& [name, s] : heard) names.push_back(name);
  const auto it = heard.find(robot);
  if (it == heard.end() && !force) {
    if (heard.empty()) {
      std::fprintf(stderr, "lost-ctl: no agent matched within %.1f s (domain %d, team %s)\n", wait_s, pc.domain, pc.team.c_str());
      return 1;
    }
    std::fprintf(stderr, "lost-ctl: error: no robot '%s' on team %s (heard: %s); --force sends it anyway\n", robot.c_str(),
                 pc.team.c_str(), joined(names).c_str());
    return 2;
  }
  if (it != heard.end() && !force && !it->second.task.empty() &&
      std::find(it->second.task.begin(), it->second.task.end(), event) == it->second.task.end()) {
    std::fprintf(stderr, "lost-ctl: error: '%s' is not in %s's task (%s); --force sends it anyway\n", event.c_str(),
                 robot.c_str(), joined(it->second.task).c_str());
    return 2;
  }
  if (it != heard.end() && !force && !it->second.goal.empty() && it->second.goal != event) {
    std::fprintf(stderr, "lost-ctl: error: %s's goal is %s, and an agent takes only its goal's Event; --force sends %s anyway\n",
                 robot.c_str(), it->second.goal.c_str(), event.c_str());
    return 2;
  }
  // lost/event is reliable and volatile: only readers matched at write time
  // get it. Every agent heard has one; wait for them all, up to the wait.
  const std::size_t agents = std::max<std::size_t>(1, heard.size());
  const auto deadline = Clock::now() + std::chrono::duration<double>(wait_s);
  while (static_cast<std::size_t>(p.matched_event_readers()) < agents && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (p.matched_event_readers() == 0) {
    std::fprintf(stderr, "lost-ctl: no agent matched within %.1f s (domain %d, team %s)\n", wait_s, pc.domain, pc.team.c_str());
    return 1;
  }
  const int listening = p.matched_event_readers();
  lost::msg::TaskEvent m;
  m.robot(robot);
  m.event(event);
  if (!p.write(m) || !p.wait_acknowledged(std::chrono::seconds(5))) {
    std::fprintf(stderr, "lost-ctl: the Event was not acknowledged\n");
    return 1;
  }
  std::printf("sent %s to %s (%d agents listening)\n", event.c_str(), robot.c_str(), listening);
  return 0;
}

int print_status(const lost::dds::ParticipantConfig& pc, double wait_s) {
  lost::dds::Endpoints e;
  e.status_reader = true;
  lost::dds::TeamParticipant p(pc, e);
  // Until no new agent has spoken for a while (they are discovered within
  // about a second of each other on one network; with DDS Security each one's
  // handshake takes longer), or the wait ends.
  const auto quiet = std::chrono::milliseconds(pc.security_enclave.empty() ? 1500 : 4000);
  std::size_t known = 0;
  auto last_new = Clock::now();
  const auto latest = hear_statuses(p, wait_s, [&](const auto& heard) {
    if (heard.size() != known) {
      known = heard.size();
      last_new = Clock::now();
    }
    return known > 0 && Clock::now() - last_new > quiet;
  });
  if (latest.empty()) {
    std::fprintf(stderr, "lost-ctl: no agent matched within %.1f s (domain %d, team %s)\n", wait_s, pc.domain, pc.team.c_str());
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
  pc.name = "lost-ctl";   // what it publishes Events as, without security
  std::string wait = "10s";
  bool force = false;
  app.add_option("--domain", pc.domain, "DDS domain id")->check(CLI::Range(0, 232))->capture_default_str();
  app.add_option("--team", pc.team, "the team (DDS partitions TEAM/*)")->capture_default_str()->check(
      lost::common::validator_from(lost::core::is_plain_name, "a team name"));
  app.add_option("--profiles", pc.profiles_file,
                 "Fast DDS XML profiles (default: FASTRTPS_DEFAULT_PROFILES_FILE, else the source tree's beside a build tree, else the installed)");
  app.add_option("--discovery-server", pc.discovery_server, "IPV4:PORT of a Fast DDS discovery server (server 0), or a ';'-separated list, position the server id");
  app.add_option("--participant-profile", pc.participant_profile, "participant profile")->capture_default_str();
  app.add_option("--interfaces", pc.interfaces, "only these network interfaces, by name or IPv4 address (wlan0,10.0.0.5)")
      ->delimiter(',')
      ->check(lost::common::validator_from(lost::dds::is_interface_entry, "an interface name or an IPv4 address"));
  std::string keystore, enclave = "operator";
  app.add_option("--keystore", keystore, "DDS Security: a lost-keys keystore (deploy/lost-keys)")->check(CLI::ExistingDirectory);
  app.add_option("--enclave", enclave, "its enclave for this tool")->capture_default_str()->check(
      lost::common::validator_from(lost::core::is_plain_name, "an enclave name"));
  std::string run;
  auto* run_opt = app.add_option("--run", run, "attach to a lost-team run by its --out folder (its run.yaml: domain, team, profiles)")
                      ->check(CLI::ExistingDirectory);
  for (const char* o : {"--domain", "--team", "--profiles", "--participant-profile", "--discovery-server"}) run_opt->excludes(o);
  app.add_option("--wait", wait, "how long to wait for agents to be discovered and answer (90s, 500ms ...)")
      ->capture_default_str();
  std::string robot, event;
  auto* ev = app.add_subcommand(
      "event",
      "give a robot an Event from outside, as a dock sensor would. The robot experiences it where it is: the Event's "
      "Place moves there for it (and, through its trails, for the team), and its trip ends. An agent takes only its "
      "current goal's Event; refused for a robot no agent's status names, an Event outside its task, or not its goal, "
      "unless --force");
  ev->add_flag("--force", force, "send it even to a robot not heard, or an Event outside the robot's task or not its goal");
  ev->add_option("ROBOT", robot, "the robot's name")->required();
  ev->add_option("EVENT", event, "the Event, e.g. home or source")->required();
  auto* st = app.add_subcommand("status", "print every agent's last status once");
  if (const auto exit_code = lost::common::parse_command_line(app, argc, argv, "lost-ctl")) return *exit_code;
  if (!run.empty())
    if (auto why = lost::dds::read_run_folder(run, pc)) return fail("--run: " + *why);
  pc.security_enclave = lost::dds::security_enclave_of(keystore, enclave, pc.security_enclave);
  if (!pc.security_enclave.empty()) pc.name = pc.security_enclave.filename().string();   // it publishes as its identity
  const auto found_profiles = lost::dds::find_profiles(pc.profiles_file);
  pc.profiles_file = found_profiles.path;
  const auto wait_s = lost::core::parse_duration(wait);
  if (!wait_s) return fail("--wait: " + wait_s.error().message);
  if (*ev) {
    if (!lost::core::is_plain_name(robot)) return fail("ROBOT '" + robot + "': 1 to 32 letters, digits, '_', '-' or '.'");
    if (!lost::core::is_plain_name(event)) return fail("EVENT '" + event + "': 1 to 32 letters, digits, '_', '-' or '.'");
  }
  // A usage error is one line: the profiles are checked before the log names them.
  if (auto why = lost::dds::check_profiles(pc.profiles_file, pc.participant_profile)) return fail(*why);
  // The profiles are always named (the one line at info); the rest is quiet unless it goes wrong.
  lost::common::setup_logging("lost-ctl", spdlog::level::info);
  spdlog::info("DDS profiles: {} ({})", found_profiles.path.empty() ? "none" : found_profiles.path, found_profiles.from);
  spdlog::set_level(spdlog::level::warn);
  try {
    if (*ev) return send_event(pc, robot, event, *wait_s, force);
    if (*st) return print_status(pc, *wait_s);
  } catch (const lost::dds::ConfigError& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lost-ctl: %s\n", e.what());
    return 1;
  }
  return 2;
}
