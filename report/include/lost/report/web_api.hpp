#pragma once
// The web console's JSON, from a TeamView: what GET /api/team, /api/trips,
// /api/robots/NAME and the stream's events carry (the README's "Web console"
// documents every field). Pure: the wall time is a parameter. Positions on
// the map are in the reference robot's frame (TeamView::on_map).
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "lost/report/team_view.hpp"

namespace lost::report {

struct WebOptions {
  std::string team;                       // the DDS team, for the page's title
  std::optional<double> optimal_trip_s;   // from --scenario: enables the efficiency
  double offline_after_s = 5.0;           // wall seconds without a status (as the console)
  bool events_allowed = false;            // --http-token: the page offers to send a robot its goal's Event
};

// The team table, the totals, the Places and every robot's current pose and
// hint on the map. `rejected` is the monitor's own count by topic/reason.
nlohmann::json team_json(const TeamView& view, double wall_now_s, const WebOptions& options,
                         const std::map<std::string, std::uint64_t>& rejected);

// The trips from the view's trip `since` on (0: all), at most `max_trips`,
// and `next`, the `since` of the call that follows.
nlohmann::json trips_json(const TeamView& view, std::size_t since, std::size_t max_trips = 5000);

// One robot: its table row, its crumbs and pose trace on the map, its frame's
// drift series and its trips. None: no such robot.
std::optional<nlohmann::json> robot_json(const TeamView& view, const std::string& name, double wall_now_s,
                                         const WebOptions& options);

// Each robot's frame rotation against the reference over its robot time:
// {robot: [[t_s, rotation_deg], ...]}.
nlohmann::json drift_json(const TeamView& view);

// A point of the map as the page takes it: [t_s, x, y], to a tenth of a second and a centimetre.
nlohmann::json map_point_json(const MapPoint& point);

// Every robot's crumbs (within the window) and pose trace on the map.
nlohmann::json map_json(const TeamView& view);

// What the map gained since `sent`: each robot's crumbs and poses placed after
// the counts in `sent`, which it then advances, and each robot's latest drift
// sample. The stream's `map` event; with a fresh cursor, the whole map.
struct MapCursor {
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> sent;   // robot: (crumbs, poses) placed so far
};
nlohmann::json map_delta_json(const TeamView& view, MapCursor& cursor);

}  // namespace lost::report
