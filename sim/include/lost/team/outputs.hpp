#pragma once
// What lost-sim writes to --out DIR: summary.json, trips.csv, crumbs.csv,
// events.svg (Figure 3), trails.svg (Figure 4), map.svg and report.html (the
// web console's page with the run inlined: report_recording.hpp).
#include <filesystem>
#include <optional>
#include <string>

#include "lost/report/report.hpp"
#include "lost/team/team.hpp"

namespace lost::team {

struct RunInfo {
  std::string scenario;
  std::string policy;
  std::uint64_t seed = 0;
  double loss = 0.0;
  std::optional<double> drift;
  double wall_seconds = 0.0;
  double setup_seconds = 0.0;   // of wall_seconds, before the first step: the map, its distance field, the optimal trip
  std::optional<double> optimal_trip_s;
};

std::string summary_json(const Team& team, const report::TeamStats& stats, const RunInfo& info);
std::string trips_csv(const Team& team);
std::string crumbs_csv(const Team& team);
// The line every figure states its run with: scenario, policy, drift, loss, seed, duration.
std::string run_caption(const RunInfo& info, double sim_seconds);
std::string events_svg(const Team& team, const sim::Scenario& scenario, const std::string& run);
std::string trails_svg(const Team& team, const std::string& run);
std::string map_svg(const Team& team, const sim::Scenario& scenario, const std::string& run);

// Writes every output into dir (created if missing); each file goes through a
// temporary name and a rename, so a reader never sees half a file. Throws
// std::runtime_error naming the file on failure.
// report_html: the page to write as report.html; empty: none.
void write_outputs(const std::filesystem::path& dir, const Team& team, const sim::Scenario& scenario,
                   const report::TeamStats& stats, const RunInfo& info, const std::string& report_html);

}  // namespace lost::team
