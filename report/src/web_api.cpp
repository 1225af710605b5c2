#include "lost/report/web_api.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lost::report {

using nlohmann::json;

namespace {
// Centimetres and tenths of a second are all a page can show: shorter JSON.
double cm(double v) { return std::round(v * 100.0) / 100.0; }
double tenth(double v) { return std::round(v * 10.0) / 10.0; }
json point(const core::Vec2& p) { return json::array({cm(p.x()), cm(p.y())}); }
json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

RobotPalette palette_of(const TeamView& view) {
  std::vector<std::string> names;
  for (const auto& [name, r] : view.robots()) names.push_back(name);
  return RobotPalette(names);
}

json frame_json(const TeamView& view, const std::string& name) {
  if (name == view.frames().reference()) return json{{"reference", true}, {"rotation_deg", 0.0}, {"scale", 1.0}};
  const auto f = view.frames().current(name);
  if (!f) return nullptr;
  return json{{"reference", false}, {"rotation_deg", cm(f->rotation_deg)}, {"scale", std::round(f->scale * 1e4) / 1e4},
              {"common_places", f->common_places}};
}

json row_json(const TeamView& view, const std::string& name, const RobotView& r, const RobotPalette& palette,
              double wall_now_s, const WebOptions& options) {
  const bool online = wall_now_s - r.status_wall_s <= options.offline_after_s;
  const std::string state = r.status ? r.status->state : "";
  json row{{"name", name},
           {"colour", palette.colour(name)},
           {"online", online},
           {"state", state},
           {"lost", online && (state == "explore" || state == "panic")},
           {"goal", r.status ? r.status->goal : ""},
           {"trips", r.trips},
           {"distance_m", tenth(r.distance_m())},
           {"life_s", tenth(r.last_stamp_s - r.first_stamp_s)},
           {"lives", r.lives},
           {"crumbs", r.crumbs},
           {"rejected_by_monitor", r.rejected},
           {"frame", frame_json(view, name)},
           {"pose", nullptr},
           {"hint", nullptr}};
  json by_reason = json::object();
  if (r.status) {
    row["stamp_s"] = tenth(r.status->stamp_s);
    row["last_event"] = r.status->last_event;
    row["since_event_s"] = tenth(r.status->stamp_s - r.status->last_event_s);
    row["rejected_by_agent"] = r.status->rejected;
    for (const auto& [reason, n] : r.status->rejected_by_reason) by_reason[reason] = n;
    if (const auto at = view.on_map(name, r.status->position)) row["pose"] = point(*at);
    if (r.status->hint)
      if (const auto at = view.on_map(name, r.status->hint->position))
        row["hint"] = json{{"at", point(*at)}, {"d", tenth(r.status->hint->d)}, {"from", r.status->hint->from}};
  }
  row["rejected_by_reason"] = by_reason;
  if (r.outside_move) row["outside_move"] = describe(*r.outside_move);
  return row;
}

json trip_json(const TripRow& t) {
  return json{{"robot", t.robot},        {"index", t.index},         {"from", t.from},
              {"to", t.to},              {"start_s", tenth(t.start_s)}, {"end_s", tenth(t.end_s)},
              {"distance_m", tenth(t.distance_m)}};
}

json points_json(const std::deque<MapPoint>& points, std::size_t newest) {
  json out = json::array();
  const std::size_t from = points.size() - std::min(newest, points.size());
  for (std::size_t i = from; i < points.size(); ++i) out.push_back(map_point_json(points[i]));
  return out;
}

json drift_sample_json(const DriftSample& s) { return json::array({tenth(s.t_s), cm(s.rotation_deg)}); }
json drift_samples_json(const std::vector<DriftSample>& samples) {
  json out = json::array();
  for (const auto& s : samples) out.push_back(drift_sample_json(s));
  return out;
}
}  // namespace

json map_point_json(const MapPoint& p) { return json::array({tenth(p.t_s), cm(p.at.x()), cm(p.at.y())}); }

json team_json(const TeamView& view, double wall_now_s, const WebOptions& options,
               const std::map<std::string, std::uint64_t>& rejected) {
  const auto stats = view.stats();
  const auto palette = palette_of(view);
  json robots = json::array();
  std::size_t online = 0;
  for (const auto& [name, r] : view.robots()) {
    robots.push_back(row_json(view, name, r, palette, wall_now_s, options));
    if (robots.back()["online"].get<bool>()) ++online;
  }
  // The Places as the reference robot has them: the map's landmarks.
  json places = json::array();
  if (const auto ref = view.robots().find(view.frames().reference()); ref != view.robots().end() && ref->second.status)
    for (const auto& p : ref->second.status->places) places.push_back(json{{"event", p.event}, {"at", point(p.location)}});
  std::optional<double> efficiency;
  if (stats.mean_trip_s && options.optimal_trip_s) efficiency = *options.optimal_trip_s / *stats.mean_trip_s;
  return json{{"team", options.team},
              {"robot_time_s", tenth(view.robot_time())},
              {"reference", view.frames().reference()},
              {"window_s", view.map_limits().crumb_window_s},
              {"places", places},
              {"robots", robots},
              {"online", online},
              {"trips", stats.total_trips},
              {"trips_per_hour", stats.trips_per_hour},
              {"first_trip_s", optional_number(stats.first_trip_s)},
              {"mean_trip_s", optional_number(stats.mean_trip_s)},
              {"optimal_trip_s", optional_number(options.optimal_trip_s)},
              {"efficiency", optional_number(efficiency)},
              {"rejected", rejected},
              {"events_allowed", options.events_allowed},
              {"unplaced_crumbs", view.unplaced_crumbs()}};
}

json trips_json(const TeamView& view, std::size_t since, std::size_t max_trips) {
  const auto& trips = view.trips();
  json out = json::array();
  std::size_t i = std::min(since, trips.size());
  for (; i < trips.size() && out.size() < max_trips; ++i) out.push_back(trip_json(trips[i]));
  return json{{"since", since}, {"next", i}, {"total", trips.size()}, {"trips", out}};
}

std::optional<json> robot_json(const TeamView& view, const std::string& name, double wall_now_s, const WebOptions& options) {
  const auto it = view.robots().find(name);
  if (it == view.robots().end()) return std::nullopt;
  const auto& r = it->second;
  json out = row_json(view, name, r, palette_of(view), wall_now_s, options);
  out["crumbs_on_map"] = points_json(r.crumbs_on_map, r.crumbs_on_map.size());
  out["poses_on_map"] = points_json(r.poses_on_map, r.poses_on_map.size());
  out["drift"] = drift_samples_json(view.frames().samples(name));
  json trips = json::array();
  for (const auto& t : view.trips())
    if (t.robot == name) trips.push_back(trip_json(t));
  out["trip_log"] = trips;
  if (r.status) {
    json places = json::array();
    for (const auto& p : r.status->places) places.push_back(json{{"event", p.event}, {"own", point(p.location)}});
    out["places"] = places;
  }
  return out;
}

json drift_json(const TeamView& view) {
  json out = json::object();
  for (const auto& name : view.frames().robots()) out[name] = drift_samples_json(view.frames().samples(name));
  return out;
}

json map_json(const TeamView& view) {
  MapCursor fresh;
  return map_delta_json(view, fresh);
}

json map_delta_json(const TeamView& view, MapCursor& cursor) {
  json robots = json::object();
  for (const auto& [name, r] : view.robots()) {
    auto& [crumbs_sent, poses_sent] = cursor.sent[name];
    const auto new_crumbs = r.crumbs_placed - std::min(crumbs_sent, r.crumbs_placed);
    const auto new_poses = r.poses_placed - std::min(poses_sent, r.poses_placed);
    crumbs_sent = r.crumbs_placed;
    poses_sent = r.poses_placed;
    if (new_crumbs == 0 && new_poses == 0) continue;
    robots[name] = json{{"crumbs", points_json(r.crumbs_on_map, new_crumbs)}, {"poses", points_json(r.poses_on_map, new_poses)}};
  }
  // Each robot's latest frame drift sample, for the page's drift chart (no copy of the series: once a second).
  json drift = json::object();
  for (const auto& name : view.frames().robots())
    if (const auto& samples = view.frames().samples(name); !samples.empty())
      drift[name] = drift_sample_json(samples.back());
  return json{{"window_s", view.map_limits().crumb_window_s}, {"robots", robots}, {"drift", drift}};
}

}  // namespace lost::report
