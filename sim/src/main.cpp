// lost-sim: the whole team in one process, faster than real time.
//
//   lost-sim --scenario FILE [--robots N] [--duration 3h] [--seed 1] [--drift DEG_PER_MIN]
//            [--policy optimistic|pessimistic|none] [--loss P] [--out DIR] [--progress|--no-progress]
//            [--set SECTION.KEY=VALUE ...]
//            [--trace ROBOT[,ROBOT]] [--no-html] [--threads N]
//
// Writes summary.json, trips.csv, crumbs.csv, events.svg, trails.svg, map.svg
// and report.html (unless --no-html) to --out (default ./lost-out) and ends
// stdout with Table I and the efficiency.
// --trace adds trace.jsonl there: one line per traced robot per second (team/trace.hpp).
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cstdio>
#include <iostream>
#include <thread>

#include "lost/common/cli.hpp"
#include "lost/common/log.hpp"
#include "lost/core/units.hpp"
#include "lost/sim/params_yaml.hpp"
#include "lost/sim/scenario.hpp"
#include "lost/sim/yaml_keys.hpp"
#include "lost/sim/shortest_path.hpp"
#include "lost/team/outputs.hpp"
#include "lost/team/report_recording.hpp"
#include "lost/team/team.hpp"
#include "lost/team/trace.hpp"

namespace {

struct Args {
  std::string scenario;
  std::size_t robots = 0;
  std::string duration = "3h";
  std::uint64_t seed = 1;
  std::optional<double> drift;
  std::optional<std::string> policy;   // default: the scenario's lost.policy (optimistic)
  double loss = 0.0;
  std::string out = "lost-out";
  std::optional<bool> progress;
  std::vector<std::string> trace;
  bool no_html = false;
  std::size_t threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::string> settings;   // --set SECTION.KEY=VALUE, over the scenario's sections
};

int fail(const std::string& message) { return lost::common::usage_error("lost-sim", message); }

void show_progress(const lost::team::Team& team, double wall_s, bool final_line) {
  const double t = team.time();
  const int h = static_cast<int>(t) / 3600, m = static_cast<int>(t) / 60 % 60, s = static_cast<int>(t) % 60;
  std::fprintf(stderr, "\rsim %02d:%02d:%02d  trips %zu  speed-up %.0fx   %s", h, m, s, team.trips().size(),
               wall_s > 0 ? t / wall_s : 0.0, final_line ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace

int main(int argc, char** argv) {
  lost::common::setup_logging("lost-sim", spdlog::level::warn);
  Args a;
  CLI::App app{"lost-sim: a LOST robot team in one process, faster than real time"};
  app.add_option("--scenario", a.scenario, "scenario YAML")->required();
  app.add_option("--robots", a.robots, "team size (default: the scenario's robots)")->check(CLI::Range(1, 100000));
  app.add_option("--duration", a.duration, "simulated time: 90s, 20min, 3h")->capture_default_str();
  app.add_option("--seed", a.seed, "random seed; the same seed gives the same outputs")->capture_default_str();
  app.add_option("--drift", a.drift, "every robot's heading-drift magnitude (deg/min), keeping its sign")
      ->check(CLI::Range(0.0, 360.0));
  app.add_option("--policy", a.policy, "merge policy (default: the scenario's lost.policy, optimistic)")
      ->check(CLI::IsMember({"optimistic", "pessimistic", "none"}));
  app.add_option("--loss", a.loss, "probability a trail is lost, per receiver")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  app.add_option("--out", a.out, "output folder")->capture_default_str();
  app.add_option("--set", a.settings, "SECTION.KEY=VALUE over the scenario's lost, controller, reading or compass section "
                 "(repeatable), e.g. --set lost.decay_s=720");
  app.add_option("--trace", a.trace, "write OUT/trace.jsonl for these robots, one line per second")->delimiter(',');
  app.add_option("--threads", a.threads, "threads for the robots' sensing and thinking (default: the machine's cores); "
                 "the outputs are the same for any count")->check(CLI::Range(1, 256))->capture_default_str();
  app.add_flag("--no-html", a.no_html, "no report.html (a sweep saves the recording's time and memory)");
  bool progress_on = false, progress_off = false;
  auto* on = app.add_flag("--progress", progress_on, "progress line on stderr even when not a terminal");
  auto* off = app.add_flag("--no-progress", progress_off, "no progress line");
  on->excludes(off);
  if (const auto exit_code = lost::common::parse_command_line(app, argc, argv, "lost-sim")) return *exit_code;
  if (progress_on) a.progress = true;
  if (progress_off) a.progress = false;
  const bool progress = a.progress.value_or(::isatty(STDERR_FILENO) != 0);

  auto duration = lost::core::parse_duration(a.duration);
  if (!duration) return fail("--duration: " + duration.error().message);
  auto scenario = lost::sim::load_scenario(a.scenario);
  if (!scenario) return fail(scenario.error().code.what());

  lost::team::TeamOptions options;
  options.robots = a.robots;
  options.duration_s = *duration;
  options.seed = a.seed;
  options.drift_deg_per_min = a.drift;
  options.loss = a.loss;
  options.lost = scenario->lost;
  options.controller = scenario->controller;
  options.reading = scenario->reading;
  options.compass = scenario->compass;
  options.threads = a.threads;
  for (const auto& setting : a.settings) {
    try {
      lost::sim::apply_setting(setting, options.lost, options.controller, options.reading, options.compass);
    } catch (const lost::sim::yaml::KeyError& e) {
      return fail("--set " + setting + ": " + e.field + ": " + e.message);
    }
  }
  if (a.policy) options.lost.policy = *lost::core::merge_policy_from_string(*a.policy);
  const std::string policy(lost::core::to_string(options.lost.policy));

  const auto wall_start = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  lost::team::Team team(*scenario, options);
  std::optional<lost::team::Trace> trace;
  if (!a.trace.empty()) {
    std::vector<std::size_t> traced;
    for (const auto& name : a.trace) {
      const auto& robots = team.robots();
      const auto it = std::find_if(robots.begin(), robots.end(), [&](const auto& r) { return r.name == name; });
      if (it == robots.end()) {
        std::string names;
        for (const auto& r : robots) names += (names.empty() ? "" : ", ") + r.name;
        return fail("--trace: no robot '" + name + "' in this team (" + names + ")");
      }
      traced.push_back(static_cast<std::size_t>(it - robots.begin()));
    }
    try {
      std::filesystem::create_directories(a.out);
      trace.emplace(std::filesystem::path(a.out) / "trace.jsonl", traced);
    } catch (const std::exception& e) {
      return fail(e.what());
    }
  }
  const auto optimal_trip_s = [&] {
    lost::team::ParallelFor legs_pool(a.threads);   // for the set-up alone: its workers end with it
    return lost::sim::optimal_trip_s(*scenario, team.world().field(), team.world().body_params().radius,
                                     options.controller.cruise_speed,
                                     [&](std::size_t n, const std::function<void(std::size_t)>& f) { legs_pool.run(n, f); });
  }();
  const double setup_s = wall();
  std::optional<lost::team::ReportRecording> recording;
  if (!a.no_html) recording.emplace(team, options.duration_s, optimal_trip_s);
  double next_progress = 0.5;
  while (!team.done()) {
    team.step();
    if (trace) trace->sample(team);
    if (recording) recording->sample(team);
    if (progress && wall() >= next_progress) {
      show_progress(team, wall(), false);
      next_progress = wall() + 0.5;
    }
  }
  if (progress) show_progress(team, wall(), true);

  lost::team::RunInfo info;
  info.scenario = a.scenario;
  info.policy = policy;
  info.seed = a.seed;
  info.loss = a.loss;
  info.drift = a.drift;
  info.wall_seconds = wall();
  info.setup_seconds = setup_s;
  info.optimal_trip_s = optimal_trip_s;
  // The run's length, not the clock's last step: steps of 0.1 s summed can end
  // a hair past --duration, which made an empty last hour.
  const auto stats = lost::report::team_stats(team.trips(), team.lives(), std::min(team.time(), options.duration_s));
  try {
    const std::string run = lost::team::run_caption(info, team.time());
    lost::team::write_outputs(a.out, team, *scenario, stats, info, recording ? recording->page(run) : std::string());
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  std::printf("lost-sim: %zu robots, %s, policy %s, seed %llu: %.0f s simulated in %.2f s (%.0fx)\n", team.robots().size(),
              a.scenario.c_str(), policy.c_str(), static_cast<unsigned long long>(a.seed), team.time(), info.wall_seconds,
              team.time() / std::max(info.wall_seconds, 1e-9));
  std::printf("outputs in %s/\n\n%s", a.out.c_str(), lost::report::table_i(stats, info.optimal_trip_s).c_str());
  return 0;
}
