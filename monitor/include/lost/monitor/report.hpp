#pragma once
// `lost-monitor report DIR`: the paper's results rebuilt from the monitor's
// logs alone (trips.csv, status.csv, crumbs.csv): Table I, and events.svg
// (Figure 3), trails.svg (Figure 4) and drift.svg (frame rotation against a
// reference robot over time), drawn by the same lost::report code as lost-sim.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lost::monitor {

struct ReportOptions {
  std::optional<double> optimal_trip_s;   // from a scenario: adds the efficiency
  std::vector<std::string> places;        // plotting order (start Event first); empty: as the trips give them
  std::string reference;                  // frame reference; empty: the first robot with two Places
  std::filesystem::path out;              // where the SVGs go; empty: the log folder
  std::string run;                        // more about the run for the figures (e.g. "scenario office.yaml")
  std::filesystem::path html;             // --html FILE: the web console's page with the run inlined; empty: none
};

struct Report {
  std::string table;                      // Table I and the efficiency
  std::vector<std::filesystem::path> written;
  std::size_t bad_lines = 0;              // log lines that did not parse, skipped
};

// With options.html, also the run as one self-contained HTML file: the web
// console's page fed from the logs, with a slider over robot time (frames of
// the team table every 30 s of robot time or more, at most about 300; every
// crumb on the reference's frame, with the frame estimate of its time).
// Throws std::runtime_error naming the file when trips.csv is missing or a
// log has the wrong header; a missing status.csv or crumbs.csv only leaves
// its figures empty.
Report build_report(const std::filesystem::path& dir, const ReportOptions& options);

}  // namespace lost::monitor
