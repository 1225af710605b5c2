#include "lost/team/outputs.hpp"

#include "lost/common/files.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lost::team {

namespace rep = lost::report;

namespace {
std::string num(double v, int decimals = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}
std::string opt(const std::optional<double>& v, int decimals = 3) { return v ? num(*v, decimals) : "null"; }
std::string quoted(const std::string& s) { return "\"" + rep::json_escape(s) + "\""; }
// Robot and Event names are checked to be plain, but quote anything odd.
std::string field(const std::string& s) { return rep::csv_field(s); }

}  // namespace

std::string summary_json(const Team& team, const rep::TeamStats& stats, const RunInfo& info) {
  std::ostringstream j;
  j << "{\n";
  j << "  \"scenario\": " << quoted(info.scenario) << ",\n";
  j << "  \"policy\": " << quoted(info.policy) << ",\n";
  j << "  \"robots\": " << team.robots().size() << ",\n";
  j << "  \"seed\": " << info.seed << ",\n";
  j << "  \"loss\": " << num(info.loss, 3) << ",\n";
  j << "  \"drift_deg_per_min\": " << opt(info.drift) << ",\n";
  j << "  \"sim_seconds\": " << num(team.time(), 1) << ",\n";
  j << "  \"wall_seconds\": " << num(info.wall_seconds, 3) << ",\n";
  j << "  \"setup_seconds\": " << num(info.setup_seconds, 3) << ",\n";
  j << "  \"total_trips\": " << stats.total_trips << ",\n";
  j << "  \"first_trip_s\": " << opt(stats.first_trip_s, 1) << ",\n";
  j << "  \"mean_trip_s\": " << opt(stats.mean_trip_s, 2) << ",\n";
  j << "  \"optimal_trip_s\": " << opt(info.optimal_trip_s, 2) << ",\n";
  std::optional<double> efficiency;
  if (stats.mean_trip_s && info.optimal_trip_s) efficiency = *info.optimal_trip_s / *stats.mean_trip_s;
  j << "  \"efficiency\": " << opt(efficiency, 4) << ",\n";
  j << "  \"trips_per_hour\": [";
  for (std::size_t h = 0; h < stats.trips_per_hour.size(); ++h) j << (h ? ", " : "") << stats.trips_per_hour[h];
  j << "],\n";
  j << "  \"per_robot\": [\n";
  for (std::size_t i = 0; i < stats.per_robot.size(); ++i) {
    const auto& r = stats.per_robot[i];
    j << "    {\"name\": " << quoted(r.name) << ", \"trips\": " << r.trips << ", \"distance_m\": " << num(r.distance_m, 1)
      << ", \"lifetime_min\": " << num(r.lifetime_min, 2) << "}" << (i + 1 < stats.per_robot.size() ? "," : "") << "\n";
  }
  j << "  ],\n";
  const auto rejected = team.rejected();
  j << "  \"rejected\": {";
  for (std::size_t k = 0; k < rejected.size(); ++k)
    j << (k ? ", " : "") << quoted(std::string(core::to_string(static_cast<core::Reject>(k)))) << ": " << rejected[k];
  j << "},\n";
  j << "  \"trails\": {\"sent\": " << team.bus().sent() << ", \"delivered\": " << team.bus().delivered()
    << ", \"lost\": " << team.bus().lost() << "},\n";
  j << "  \"contacts\": " << team.contacts() << "\n";
  j << "}\n";
  return j.str();
}

std::string trips_csv(const Team& team) {
  std::ostringstream out;
  out << "robot,index,from,to,start_s,end_s,duration_s,distance_m\n";
  for (const auto& t : team.trips())
    out << field(t.robot) << ',' << t.index << ',' << field(t.from) << ',' << field(t.to) << ',' << num(t.start_s, 1) << ','
        << num(t.end_s, 1) << ',' << num(t.duration_s(), 1) << ',' << num(t.distance_m, 2) << '\n';
  return out.str();
}

std::string crumbs_csv(const Team& team) {
  std::ostringstream out;
  out << "robot,t,event,d,x,y,true_x,true_y\n";
  for (const auto& c : team.crumbs())
    out << field(team.robots()[c.robot].name) << ',' << num(c.t_s, 1) << ',' << field(c.event) << ',' << num(c.d, 1) << ','
        << num(c.own.x()) << ',' << num(c.own.y()) << ',' << num(c.truth.x()) << ',' << num(c.truth.y()) << '\n';
  return out.str();
}

namespace {
std::vector<std::string> names(const Team& team) {
  std::vector<std::string> out;
  for (const auto& r : team.robots()) out.push_back(r.name);
  return out;
}
// Per robot of the team, in the palette's order (by name).
template <class T>
std::vector<T> by_palette(const Team& team, const rep::RobotPalette& palette, const std::vector<T>& by_robot) {
  std::vector<T> out(palette.names().size());
  for (std::size_t i = 0; i < team.robots().size() && i < by_robot.size(); ++i) {
    const auto& sorted = palette.names();
    const auto rank = static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), team.robots()[i].name) - sorted.begin());
    out[rank] = by_robot[i];
  }
  return out;
}
}  // namespace

std::string run_caption(const RunInfo& info, double sim_seconds) {
  std::string drift = info.drift ? "drift " + num(*info.drift, 2) + " deg/min" : std::string("the scenario's drifts");
  return std::filesystem::path(info.scenario).filename().string() + " · policy " + info.policy + " · " + drift + " · loss " +
         num(100.0 * info.loss, 0) + "% · seed " + std::to_string(info.seed) + " · " + rep::robot_time_span(sim_seconds);
}

std::string events_svg(const Team& team, const sim::Scenario& scenario, const std::string& run) {
  const rep::RobotPalette palette(names(team));
  const auto places = rep::place_order(scenario.start_event, scenario.task);
  return rep::events_svg(palette, rep::visits_from_trips(palette.names(), places, team.trips()), places, team.time(), run);
}

std::string trails_svg(const Team& team, const std::string& run) {
  const rep::RobotPalette palette(names(team));
  std::vector<std::vector<core::Vec2>> crumbs(team.robots().size());
  for (const auto& c : team.crumbs()) crumbs[c.robot].push_back(c.own);
  return rep::trails_svg(palette, by_palette(team, palette, crumbs), run);
}

std::string map_svg(const Team& team, const sim::Scenario& scenario, const std::string& run) {
  const rep::RobotPalette palette(names(team));
  const auto& map = scenario.map;
  rep::WallGrid grid{map.width(), map.height(), map.resolution(), map.origin(), {}};
  grid.wall.resize(static_cast<std::size_t>(map.width()) * map.height());
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c) grid.wall[map.index(c, r)] = map.occupied(c, r) ? 1 : 0;
  std::vector<rep::MarkedPlace> places;
  for (const auto& p : scenario.places) places.push_back({p.event, p.position, p.radius});
  return rep::map_svg(grid, places, palette, by_palette(team, palette, team.paths()), run);
}

void write_outputs(const std::filesystem::path& dir, const Team& team, const sim::Scenario& scenario,
                   const rep::TeamStats& stats, const RunInfo& info, const std::string& report_html) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
  common::write_file_atomic(dir / "summary.json", summary_json(team, stats, info));
  common::write_file_atomic(dir / "trips.csv", trips_csv(team));
  common::write_file_atomic(dir / "crumbs.csv", crumbs_csv(team));
  const std::string run = run_caption(info, team.time());
  common::write_file_atomic(dir / "events.svg", events_svg(team, scenario, run));
  common::write_file_atomic(dir / "trails.svg", trails_svg(team, run));
  common::write_file_atomic(dir / "map.svg", map_svg(team, scenario, run));
  if (!report_html.empty()) common::write_file_atomic(dir / "report.html", report_html);
}

}  // namespace lost::team
