#include "lost/monitor/report.hpp"

#include <algorithm>
#include <map>

#include "lost/common/files.hpp"
#include "lost/core/report.hpp"
#include "lost/monitor/csv.hpp"
#include "lost/monitor/team_view.hpp"

namespace lost::monitor {

namespace rep = core::report;

Report build_report(const std::filesystem::path& dir, const ReportOptions& options) {
  Report report;
  TeamView view(core::FrameTracker(core::TrailLimits{}, options.reference));

  const auto status_path = dir / "status.csv";
  if (std::filesystem::exists(status_path)) {
    const CsvFile statuses = read_csv(status_path, kStatusHeader);
    report.bad_lines += statuses.bad_lines;
    for (const auto& record : statuses.records) {
      const auto s = parse_status(record.fields);
      if (!s) {
        ++report.bad_lines;
        continue;
      }
      view.on_status(*s, 0.0);
    }
  }
  const CsvFile trips = read_csv(dir / "trips.csv", kTripsHeader);
  report.bad_lines += trips.bad_lines;
  for (const auto& record : trips.records) {
    const auto t = parse_trip(record.fields);
    if (!t) {
      ++report.bad_lines;
      continue;
    }
    view.on_trip(*t);
  }
  std::map<std::string, std::vector<core::Vec2>> crumbs_by_robot;
  const auto crumbs_path = dir / "crumbs.csv";
  if (std::filesystem::exists(crumbs_path)) {
    const CsvFile crumbs = read_csv(crumbs_path, kCrumbsHeader);
    report.bad_lines += crumbs.bad_lines;
    for (const auto& record : crumbs.records) {
      const auto c = parse_crumb(record.fields);
      if (!c) {
        ++report.bad_lines;
        continue;
      }
      crumbs_by_robot[c->robot].push_back(c->position);
    }
  }

  std::vector<std::string> robots;
  for (const auto& [name, r] : view.robots()) robots.push_back(name);
  for (const auto& [name, c] : crumbs_by_robot)
    if (std::find(robots.begin(), robots.end(), name) == robots.end()) robots.push_back(name);

  std::vector<std::string> places = options.places;
  for (const auto& t : view.trips())
    for (const auto* e : {&t.from, &t.to})
      if (std::find(places.begin(), places.end(), *e) == places.end()) places.push_back(*e);

  std::vector<std::vector<core::Vec2>> crumbs;
  for (const auto& name : robots) crumbs.push_back(crumbs_by_robot[name]);
  const double duration = std::max(view.robot_time(), 60.0);

  const auto write = [&](const char* name, const std::string& svg) {
    common::write_file_atomic(dir / name, svg);
    report.written.push_back(dir / name);
  };
  write("events.svg", rep::events_svg(robots, rep::visits_from_trips(robots, places, view.trips()), places, duration));
  write("trails.svg", rep::trails_svg(robots, crumbs));
  write("drift.svg", rep::drift_svg(view.frames().robots(), view.frames().series(),
                                    view.frames().reference().empty() ? "-" : view.frames().reference()));
  report.table = rep::table_i(view.stats(), options.optimal_trip_s);
  return report;
}

}  // namespace lost::monitor
