// lost-monitor: the team's log and live console.
//
//   lost-monitor [--domain N] [--team NAME] [--scenario FILE] [--robots A,B] [--out DIR] [--console|--no-console]
//                [--duration D] [--profiles FILE] [--participant-profile NAME] [--run LOST_TEAM_OUT]
//                [--discovery-server IPV4:PORT] [--reference ROBOT] [--log-level LEVEL]
//                [--http [ADDR:]PORT [--http-token TOKEN]]
//   lost-monitor report DIR [--scenario FILE] [--reference ROBOT] [--out DIR] [--html FILE]
//
// SIGINT and SIGTERM stop it cleanly (exit 0). Errors: one line, exit 2.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cstdio>

#include "lost/common/cli.hpp"
#include "lost/common/files.hpp"
#include "lost/dds/profiles.hpp"
#include "lost/dds/run_folder.hpp"
#include "lost/common/log.hpp"
#include "lost/common/process.hpp"
#include "lost/core/controller.hpp"
#include "lost/report/report.hpp"
#include "lost/core/units.hpp"
#include "lost/dds/interfaces.hpp"
#include "lost/monitor/monitor_node.hpp"
#include "lost/dds/security.hpp"
#include "lost/monitor/report.hpp"
#include "lost/sim/scenario.hpp"
#include "lost/sim/shortest_path.hpp"
#include "lost/sim/world.hpp"

namespace {

int fail(const std::string& message) { return lost::common::usage_error("lost-monitor", message); }

// What a scenario tells the monitor: the task's Events, their plotting order, the optimum.
struct TaskInfo {
  std::vector<std::string> events, places;
  std::optional<double> optimal_trip_s;
};
std::optional<TaskInfo> task_info(const std::string& file, std::string& error) {
  if (file.empty()) return TaskInfo{};
  auto scenario = lost::sim::load_scenario(file);
  if (!scenario) {
    error = scenario.error().code.what();
    return std::nullopt;
  }
  TaskInfo info;
  info.places = lost::report::place_order(scenario->start_event, scenario->task);
  info.events = info.places;
  const lost::sim::DistanceField field(scenario->map);
  info.optimal_trip_s = lost::sim::optimal_trip_s(*scenario, field, lost::sim::BodyParams{}.radius,
                                                  lost::core::ControllerParams{}.cruise_speed);
  return info;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lost-monitor: logs a LOST team's trips, crumbs and status, and draws its console"};
  lost::monitor::MonitorConfig config;
  std::optional<std::string> duration;
  std::string scenario, log_level = "info", out = config.out_dir.string(), profiles;
  bool console_on = false, console_off = false;
  app.add_option("--domain", config.domain, "DDS domain id")->check(CLI::Range(0, 232))->capture_default_str();
  app.add_option("--team", config.team, "the team (DDS partitions TEAM/*)")->capture_default_str()->check(
      lost::common::validator_from(lost::core::is_plain_name, "a team name"));
  app.add_option("--scenario", scenario, "scenario YAML: the task's Events and the map, for the efficiency");
  app.add_option("--out", out, "log folder")->capture_default_str();
  auto* on = app.add_flag("--console", console_on, "draw the console even when stdout is not a terminal (one line per update)");
  auto* off = app.add_flag("--no-console", console_off, "no console");
  on->excludes(off);
  app.add_option("--duration", duration, "stop after this wall time (90s, 20min, 3h); default: run until a signal");
  app.add_option("--profiles", profiles,
                 "Fast DDS XML profiles (default: FASTRTPS_DEFAULT_PROFILES_FILE, else the source tree's beside a build tree, else the installed)");
  std::string keystore, enclave = "monitor";
  app.add_option("--keystore", keystore, "DDS Security: a lost-keys keystore (deploy/lost-keys)")->check(CLI::ExistingDirectory);
  auto* enclave_opt = app.add_option("--enclave", enclave, "its enclave for this tool")->capture_default_str()->check(
      lost::common::validator_from(lost::core::is_plain_name, "an enclave name"));
  std::string enclave_dir;
  app.add_option("--enclave-dir", enclave_dir,
                 "DDS Security from this folder of enclave files (systemd's %d with LoadCredential=)")
      ->excludes(enclave_opt)
      ->excludes("--keystore");
  std::string run;
  auto* run_opt = app.add_option("--run", run, "attach to a lost-team run by its --out folder (its run.yaml: domain, team, profiles)")
                      ->check(CLI::ExistingDirectory);
  app.add_option("--reference", config.reference, "frame reference robot (default: the first with two Places)");
  app.add_option("--robots", config.robots,
                 "the team's robots (tanis,bug,...): samples of any other are rejected as not_in_team (default: any)")
      ->delimiter(',')
      ->check(lost::common::validator_from(lost::core::is_plain_name, "a robot name"));
  app.add_option("--discovery-server", config.discovery_server, "IPV4:PORT of a Fast DDS discovery server (server 0), or a ';'-separated list, position the server id");
  app.add_option("--participant-profile", config.participant_profile, "participant profile")->capture_default_str();
  app.add_option("--interfaces", config.interfaces, "only these network interfaces, by name or IPv4 address (wlan0,10.0.0.5)")
      ->delimiter(',')
      ->check(lost::common::validator_from(lost::dds::is_interface_entry, "an interface name or an IPv4 address"));
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->capture_default_str();
  std::string http, http_token;
  app.add_option("--http", http,
                 "serve the web console at [ADDR:]PORT (ADDR default 127.0.0.1; PORT 0: any free one, logged)");
  app.add_option("--http-token", http_token,
                 "allow POST /api/event (sending a task Event from the page) with this bearer token; default: off")
      ->needs("--http");
  for (const char* o : {"--domain", "--team", "--profiles", "--participant-profile", "--discovery-server"}) run_opt->excludes(o);

  std::string report_dir, report_scenario, report_reference;
  auto* report = app.add_subcommand("report", "rebuild Table I and the figures from a log folder");
  report->add_option("DIR", report_dir, "the monitor's --out folder")->required()->check(CLI::ExistingDirectory);
  report->add_option("--scenario", report_scenario, "scenario YAML: Place order and the efficiency");
  report->add_option("--reference", report_reference, "frame reference robot (default: the first with two Places)");
  std::string report_out, report_html;
  report->add_option("--html", report_html, "also write the run as one self-contained HTML file, replayed with a slider");
  report->add_option("--out", report_out,
                     "folder for the SVGs (default: DIR when it is writable, else the current directory)");
  if (const auto exit_code = lost::common::parse_command_line(app, argc, argv, "lost-monitor")) return *exit_code;

  const auto level = lost::common::parse_log_level(log_level);
  if (!level) return fail("--log-level: '" + log_level + "' is not a log level");
  lost::common::setup_logging("lost-monitor", *level);

  if (*report) {
    std::string error;
    const auto info = task_info(report_scenario, error);
    if (!info) return fail(error);
    try {
      // /var/lib/lost/monitor is the lost user's: anyone else gets the figures here.
      if (report_out.empty()) report_out = ::access(report_dir.c_str(), W_OK) == 0 ? report_dir : ".";
      std::error_code ec;
      std::filesystem::create_directories(report_out, ec);
      if (ec) return fail("--out " + report_out + ": " + ec.message());
      const std::string about =
          report_scenario.empty() ? "" : "scenario " + std::filesystem::path(report_scenario).filename().string();
      const auto result =
          lost::monitor::build_report(report_dir, {info->optimal_trip_s, info->places, report_reference, report_out, about, report_html});
      if (result.bad_lines > 0) spdlog::warn("{}: {} log lines did not parse and were skipped", report_dir, result.bad_lines);
      std::printf("%s", result.table.c_str());
      for (const auto& f : result.written) std::printf("wrote %s\n", f.c_str());
    } catch (const std::exception& e) {
      return fail(e.what());
    }
    return 0;
  }

  if (duration) {
    const auto seconds = lost::core::parse_duration(*duration);
    if (!seconds) return fail("--duration: " + seconds.error().message);
    config.duration_s = *seconds;
  }
  std::string error;
  const auto info = task_info(scenario, error);
  if (!info) return fail(error);
  config.events = info->events;
  config.optimal_trip_s = info->optimal_trip_s;
  config.out_dir = out;
  lost::dds::ParticipantConfig pc;
  if (!run.empty()) {
    if (auto why = lost::dds::read_run_folder(run, pc)) return fail("--run: " + *why);
    config.domain = pc.domain;
    config.team = pc.team;
    profiles = pc.profiles_file;
    config.participant_profile = pc.participant_profile;
    config.discovery_server = pc.discovery_server;
  }
  config.security_enclave =
      enclave_dir.empty() ? lost::dds::security_enclave_of(keystore, enclave, pc.security_enclave) : std::filesystem::path(enclave_dir);
  const auto found_profiles = lost::dds::find_profiles(profiles);
  config.profiles = found_profiles.path;
  const bool tty = ::isatty(STDOUT_FILENO) != 0;
  config.console = console_off                 ? lost::monitor::ConsoleMode::off
                   : tty                       ? lost::monitor::ConsoleMode::table
                   : console_on                ? lost::monitor::ConsoleMode::lines
                                               : lost::monitor::ConsoleMode::off;

  if (!http.empty()) {
    lost::monitor::WebConfig web;
    if (auto why = lost::monitor::parse_http_option(http, web)) return fail(*why);
    if (!http_token.empty() && (http_token.size() < 16 || http_token.size() > 256 ||
                                http_token.find_first_of(" \t\r\n") != std::string::npos))
      return fail("--http-token: 16 to 256 characters, no spaces");
    web.token = http_token;
    config.http = web;
  }

  // Before any file is made: what the user can fix is one line and exit 2.
  if (auto why = lost::dds::check_profiles(config.profiles.string(), config.participant_profile)) return fail(*why);
  if (!config.security_enclave.empty())
    if (auto why = lost::dds::check_enclave(config.security_enclave)) return fail(*why);

  spdlog::info("DDS profiles: {} ({})", found_profiles.path.empty() ? "none" : found_profiles.path, found_profiles.from);
  if (config.http && !lost::monitor::is_loopback(config.http->address) && config.http->token.empty())
    spdlog::warn("--http {}: not a loopback address, and no --http-token: anyone who reaches this host on port {} "
                 "sees the team's robots, states, trips and the map of their crumbs",
                 config.http->address, config.http->port);
  const sigset_t stop_signals = lost::common::block_stop_signals();
  lost::common::log_terminate();
  try {
    lost::monitor::MonitorNode node(config);
    lost::common::run_until_stop_signal(stop_signals, [&] { node.run(); }, [&] { node.stop(); });
  } catch (const lost::common::FolderBusy& e) {
    return fail(std::string(e.what()) + ": one monitor per --out folder");
  } catch (const lost::dds::ConfigError& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
