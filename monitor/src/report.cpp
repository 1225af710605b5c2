#include "lost/monitor/report.hpp"

#include <algorithm>
#include <map>

#include "lost/common/files.hpp"
#include "lost/report/report.hpp"
#include "lost/monitor/csv.hpp"
#include "lost/monitor/team_view.hpp"
#include "lost/monitor/web_api.hpp"
#include "lost/report/web_page.hpp"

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
// The logs in robot-time order, folded into a TeamView, sampled into the
// report page's data (web_page.hpp).
nlohmann::json replay_json(const std::filesystem::path& dir, const ReportOptions& options, const std::string& about,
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
  for (std::size_t i = 0; i < statuses.size(); ++i) items.push_back({statuses[i].stamp_s, 0, i});
  for (std::size_t i = 0; i < crumbs.size(); ++i) items.push_back({crumbs[i].stamp_s, 1, i});
  for (std::size_t i = 0; i < trips.size(); ++i) items.push_back({trips[i].end_s, 2, i});
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.t_s < b.t_s || (a.t_s == b.t_s && a.kind < b.kind); });

  TeamView view(rep::FrameTracker(core::TrailLimits{}, options.reference));
  // Robot time stands in for the wall time: offline after 30 s without a status (the log keeps one per 10 s).
  const WebOptions web{"", options.optimal_trip_s, 30.0};
  const double end = items.empty() ? 0.0 : items.back().t_s;
  const double period = std::max(30.0, end / 300.0);
  nlohmann::json frames = nlohmann::json::array(), mapped = nlohmann::json::object();
  double next_frame = period;
  for (const auto& item : items) {
    for (; item.t_s >= next_frame; next_frame += period) frames.push_back(team_json(view, next_frame, web, {}));
    if (item.kind == 0) view.on_status(statuses[item.index], statuses[item.index].stamp_s);
    if (item.kind == 2) view.on_trip(trips[item.index]);
    if (item.kind == 1) {
      const auto& c = crumbs[item.index];
      if (const auto at = view.on_map(c.robot, c.position)) mapped[c.robot].push_back(map_point_json({c.stamp_s, *at}));
      view.on_crumb(c.robot, c.stamp_s, c.position);
    }
  }
  frames.push_back(team_json(view, end, web, {}));
  return nlohmann::json{{"about", about},
                        {"window_s", view.map_limits().crumb_window_s},
                        {"frames", frames},
                        {"trips", trips_json(view, 0, view.trips().size())["trips"]},
                        {"crumbs", mapped},
                        {"poses", nlohmann::json::object()},   // not logged: the page traces the crumbs
                        {"drift", drift_json(view)}};
}
}  // namespace

Report build_report(const std::filesystem::path& dir, const ReportOptions& options) {
  Report report;
  TeamView view(report::FrameTracker(core::TrailLimits{}, options.reference));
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
    common::write_file_atomic(options.html, rep::report_page(replay_json(dir, options, run, ignored).dump()));
    report.written.push_back(options.html);
  }
  return report;
}

}  // namespace lost::monitor
