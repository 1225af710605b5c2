#pragma once
// The paper's results from trip logs: Table I, trips per hour, efficiency, and
// the figures as SVG text (Figure 3: event times; Figure 4: crumbs in each
// robot's localization space; the map with ground-truth paths; frame drift).
// Pure: data in, text out. lost-sim and lost-monitor both write these, so
// their reports are the same code.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lost/core/events.hpp"
#include "lost/core/geometry.hpp"
#include "lost/core/merge.hpp"
#include "lost/core/task_cycle.hpp"

namespace lost::core {
class Agent;
}

namespace lost::report {

struct TripRow {
  std::string robot;
  std::uint32_t index = 0;
  std::string from, to;
  double start_s = 0.0, end_s = 0.0;
  double distance_m = 0.0;
  double duration_s() const { return end_s - start_s; }
};

// A robot's trip with its Events by name, as logs and messages carry it.
TripRow trip_row(const std::string& robot, const core::TripRecord& trip, const core::EventSet& events);

// An agent's status as lost/status and lost-monitor's status log carry it.
struct StatusRow {
  std::string robot;
  double stamp_s = 0.0;            // robot time
  std::string state, goal, last_event;
  double last_event_s = 0.0;       // robot time of the last Event
  core::Vec2 position{0.0, 0.0};         // estimate, in the robot's own frame
  std::vector<core::NamedPlace> places;  // in the robot's own frame
  std::uint64_t trips = 0;
  double distance_m = 0.0;         // odometric, since the agent started
  std::uint64_t trails_sent = 0, trails_received = 0, trails_merged = 0;
  std::uint64_t rejected = 0;      // trails this agent rejected, all reasons
  std::vector<std::string> task;   // the cycle of goal Events (not in status.csv)
  // Not in status.csv either: a status read back from the log has started_s
  // equal to its stamp and no outside Event.
  double started_s = 0.0;          // robot time when this agent started
  std::string outside_event;       // the last Event given from outside (lost-ctl); empty: none
  double outside_event_s = 0.0;    // robot time it was taken
  // Not in status.csv either: what the live console shows beside the table.
  std::vector<std::pair<std::string, std::uint64_t>> rejected_by_reason;   // its trails, by core::Reject name
  struct Hint {
    std::string from;              // the robot that dropped the crumb
    core::Vec2 position{0.0, 0.0};  // in this robot's own frame
    double d = 0.0;                // its distance-to-goal (s)
  };
  std::optional<Hint> hint;        // the crumb it steers for; none: no hint this step
};

// The agent's status at robot time `now`. `at_edge` (samples its host
// rejected before the Agent saw them) adds to the Agent's own rejections.
// started_s and the outside Event are its host's to fill.
StatusRow status_row(const core::Agent& agent, double now, const core::RejectCounts& at_edge = {});

struct RobotLife {
  std::string name;
  double start_s = 0.0, end_s = 0.0;   // when it ran
  double distance_m = 0.0;             // travelled
};

struct RobotStats {
  std::string name;
  std::size_t trips = 0;
  double distance_m = 0.0;
  double lifetime_min = 0.0;
};

struct TeamStats {
  std::size_t total_trips = 0;
  std::optional<double> first_trip_s;   // when the first robot first completed a trip
  std::optional<double> mean_trip_s;
  std::vector<std::size_t> trips_per_hour;   // by the hour in which the trip ended
  std::vector<RobotStats> per_robot;
};

TeamStats team_stats(const std::vector<TripRow>& trips, const std::vector<RobotLife>& robots, double duration_s);

// Table I as text: trips, distance and lifetime per robot, and totals; then the
// efficiency line when optimal_trip_s is known.
std::string table_i(const TeamStats& stats, std::optional<double> optimal_trip_s);

// Escapes a string for a JSON or XML text value, or a CSV field (quoted only when needed).
std::string json_escape(const std::string& s);
std::string xml_escape(const std::string& s);
std::string csv_field(const std::string& s);

// --- Figures ---
// Every figure states its run in a line under its title (`run`: scenario,
// policy, drift, loss, seed, duration, or what a log knows of them), and
// draws each robot in the colour the RobotPalette gives it.

// "25 min of robot time", "3 h 0 min of robot time": how long a figure's run was.
std::string robot_time_span(double seconds);

// One colour per robot, by the robot's rank in the team's names sorted: the
// same team gets the same colours in lost-sim's figures and the monitor's.
class RobotPalette {
 public:
  explicit RobotPalette(std::vector<std::string> team);
  const char* colour(const std::string& robot) const;   // a robot not in the team: grey
  const std::vector<std::string>& names() const { return names_; }   // sorted: the figures' order

 private:
  std::vector<std::string> names_;
};

struct Visit {
  double t_s;
  std::size_t place;   // index into the place names
};
// The Places of a task in the order the figures plot them: the start Event
// first (low, as in Figure 3), then the rest in task order.
std::vector<std::string> place_order(const std::string& start_event, const std::vector<std::string>& task);

// Each robot's visits (trip ends) by index into `places`; trips of other robots
// or to other Places are left out.
std::vector<std::vector<Visit>> visits_from_trips(const std::vector<std::string>& robots,
                                                  const std::vector<std::string>& places,
                                                  const std::vector<TripRow>& trips);
// Figure 3: a band per robot (the palette's order), a mark per visit, each
// Place at its own height. visits[i] belongs to palette.names()[i].
std::string events_svg(const RobotPalette& palette, const std::vector<std::vector<Visit>>& visits,
                       const std::vector<std::string>& places, double duration_s, const std::string& run);

// Figure 4: each robot's crumbs in its own localization space, one panel per
// robot, all at one scale, with a scale bar. crumbs[i] belongs to palette.names()[i].
std::string trails_svg(const RobotPalette& palette, const std::vector<std::vector<core::Vec2>>& crumbs, const std::string& run);

// A wall bitmap for the map figure: cells[row * width + col], row 0 at the bottom.
struct WallGrid {
  int width = 0, height = 0;
  double resolution = 0.05;
  core::Vec2 origin{0.0, 0.0};
  std::vector<std::uint8_t> wall;
};
struct MarkedPlace {
  std::string event;
  core::Vec2 position;
  double radius;
};
// The map in ground truth, with each robot's path, the Places and a scale
// bar. paths[i] belongs to palette.names()[i].
std::string map_svg(const WallGrid& grid, const std::vector<MarkedPlace>& places, const RobotPalette& palette,
                    const std::vector<std::vector<core::Vec2>>& paths, const std::string& run);

// Frame divergence: rotation (degrees) of each robot's frame against a
// reference, over robot time. series[i] belongs to palette.names()[i]; a robot
// with no samples (no two Places in common with the reference yet) is named
// in a note. An empty reference: none yet.
struct DriftSample {
  double t_s;
  double rotation_deg;
};
std::string drift_svg(const RobotPalette& palette, const std::vector<std::vector<DriftSample>>& series,
                      const std::string& reference, const std::string& run);

}  // namespace lost::report
