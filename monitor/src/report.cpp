#include "lost/monitor/report.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "lost/common/files.hpp"
#include "lost/report/report.hpp"
#include "lost/monitor/csv.hpp"
#include "lost/report/run_recorder.hpp"
#include "lost/report/team_view.hpp"

namespace lost::monitor {

namespace rep = lost::report;

namespace {
// Each record of one log, parsed, to `use`; what does not parse is counted in `bad`.
template <class Parse, class Use>
void replay(const std::filesystem::path& path, const char* header, Parse parse, Use use, std::size_t& bad) {
  const CsvFile file = read_csv(path, header);
  bad += file.bad_lines;
  for (const auto& record : file.records) {
    const auto row = parse(record.fields);
    if (row)
      use(*row);
    else
      ++bad;
  }
}
// The logs in robot-time order, recorded into the report page (run_recorder.hpp).
std::string replay_page(const std::filesystem::path& dir, const ReportOptions& options, const std::string& about,
                        std::size_t& bad) {
  std::vector<rep::StatusRow> statuses;
  std::vector<rep::TripRow> trips;
  std::vector<CrumbRow> crumbs;
  if (std::filesystem::exists(dir / "status.csv"))
    replay(dir / "status.csv", kStatusHeader, parse_status, [&](const rep::StatusRow& s) { statuses.push_back(s); }, bad);
  replay(dir / "trips.csv", kTripsHeader, parse_trip, [&](const rep::TripRow& t) { trips.push_back(t); }, bad);
  if (std::filesystem::exists(dir / "crumbs.csv"))
    replay(dir / "crumbs.csv", kCrumbsHeader, parse_crumb, [&](const CrumbRow& c) { crumbs.push_back(c); }, bad);
  struct Item {
    double t_s;
    int kind;   // 0 status, 1 crumb, 2 trip: at one time, the frame first, then its crumbs, then trips
    std::size_t index;
  };
  std::vector<Item> items;
  std::set<std::string> robots;
  for (std::size_t i = 0; i < statuses.size(); ++i) {
    items.push_back({statuses[i].stamp_s, 0, i});
    robots.insert(statuses[i].robot);
  }
  for (std::size_t i = 0; i < crumbs.size(); ++i) items.push_back({crumbs[i].stamp_s, 1, i});
  for (std::size_t i = 0; i < trips.size(); ++i) items.push_back({trips[i].end_s, 2, i});
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.t_s < b.t_s || (a.t_s == b.t_s && a.kind < b.kind); });

  rep::RunRecorder recorder({options.reference, options.optimal_trip_s, items.empty() ? 0.0 : items.back().t_s, robots.size()});
  for (const auto& item : items) {
    if (item.kind == 0) recorder.on_status(statuses[item.index]);
    if (item.kind == 1) recorder.on_crumb(crumbs[item.index].robot, crumbs[item.index].stamp_s, crumbs[item.index].position);
    if (item.kind == 2) recorder.on_trip(trips[item.index]);
  }
  return recorder.page(about);
}
}  // namespace

Report build_report(const std::filesystem::path& dir, const ReportOptions& options) {
  Report report;
  rep::TeamView view(rep::FrameTracker(core::TrailLimits{}, options.reference));
  if (std::filesystem::exists(dir / "status.csv"))
    replay(dir / "status.csv", kStatusHeader, parse_status, [&](const rep::StatusRow& s) { view.on_status(s, 0.0); },
           report.bad_lines);
  replay(dir / "trips.csv", kTripsHeader, parse_trip, [&](const rep::TripRow& t) { view.on_trip(t); }, report.bad_lines);
  std::map<std::string, std::vector<core::Vec2>> crumbs_by_robot;
  if (std::filesystem::exists(dir / "crumbs.csv"))
    replay(dir / "crumbs.csv", kCrumbsHeader, parse_crumb,
           [&](const CrumbRow& c) { crumbs_by_robot[c.robot].push_back(c.position); }, report.bad_lines);

  std::vector<std::string> robots;
  for (const auto& [name, r] : view.robots()) robots.push_back(name);
  for (const auto& [name, c] : crumbs_by_robot)
    if (std::find(robots.begin(), robots.end(), name) == robots.end()) robots.push_back(name);

  std::vector<std::string> places = options.places;
  for (const auto& t : view.trips())
    for (const auto* e : {&t.from, &t.to})
      if (std::find(places.begin(), places.end(), *e) == places.end()) places.push_back(*e);

  const rep::RobotPalette palette(robots);
  std::vector<std::vector<core::Vec2>> crumbs;
  for (const auto& name : palette.names()) crumbs.push_back(crumbs_by_robot[name]);
  std::vector<std::vector<rep::DriftSample>> drift(palette.names().size());
  const auto tracked = view.frames().robots();
  const auto series = view.frames().series();
  for (std::size_t i = 0; i < tracked.size() && i < series.size(); ++i) {
    const auto at = std::find(palette.names().begin(), palette.names().end(), tracked[i]);
    if (at != palette.names().end()) drift[static_cast<std::size_t>(at - palette.names().begin())] = series[i];
  }
  const double duration = std::max(view.robot_time(), 60.0);
  // What the logs know of the run: where they are, the team, how long.
  const std::string run = "the monitor's log " + dir.filename().string() + " · " + std::to_string(palette.names().size()) +
                          " robots · " + rep::robot_time_span(view.robot_time()) + (options.run.empty() ? "" : " · " + options.run);

  const auto write = [&](const char* name, const std::string& svg) {
    const auto to = (options.out.empty() ? dir : options.out) / name;
    common::write_file_atomic(to, svg);
    report.written.push_back(to);
  };
  write("events.svg",
        rep::events_svg(palette, rep::visits_from_trips(palette.names(), places, view.trips()), places, duration, run));
  write("trails.svg", rep::trails_svg(palette, crumbs, run));
  write("drift.svg", rep::drift_svg(palette, drift, view.frames().reference(), run));
  report.table = rep::table_i(view.stats(), options.optimal_trip_s);
  if (!options.html.empty()) {
    std::size_t ignored = 0;   // the same lines as above: counted once
    common::write_file_atomic(options.html, replay_page(dir, options, run, ignored));
    report.written.push_back(options.html);
  }
  return report;
}

}  // namespace lost::monitor
