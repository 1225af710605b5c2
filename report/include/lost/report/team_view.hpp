#pragma once
// What an observer knows of the team, folded from what it heard: the
// monitor's samples, or for a report a run replayed in robot-time order
// (run_recorder.hpp); and the ANSI console drawn from it. Pure: the wall
// time is a parameter.
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lost/report/frames.hpp"
#include "lost/report/report.hpp"

namespace lost::report {

// A Place of a robot that moved, or appeared, with an Event given from
// outside (lost-ctl): a Place the team relies on, set by hand.
struct OutsideMove {
  std::string event;
  std::optional<double> moved_m;   // none: the robot did not know the Place before
  double wall_s = 0.0;             // when the monitor saw it
};

// "its Place home moved 3.2 m by an outside Event" (or was set by one, or
// stays where it was): the console's note and the monitor's log line.
std::string describe(const OutsideMove& move);

// A point of the live map: the robot time it belongs to, and where it is in
// the reference robot's frame (mapped when it arrived, with the robot's frame
// estimate of then).
struct MapPoint {
  double t_s = 0.0;
  core::Vec2 at{0.0, 0.0};
};

// What the live map keeps per robot, in bounded memory whatever the run's length.
struct MapLimits {
  double crumb_window_s = 720.0;    // the paper's decay age a: older crumbs (robot time) leave the map
  std::size_t max_crumbs = 1000;    // per robot, the newest kept (S = 4 s gives 180 in the window)
  double pose_period_s = 5.0;       // robot time between two points of a robot's pose trace
  std::size_t max_poses = 720;      // per robot: an hour at 5 s
};

struct RobotView {
  std::optional<StatusRow> status;   // the latest
  double status_wall_s = -std::numeric_limits<double>::infinity();
  double first_stamp_s = 0.0, last_stamp_s = 0.0;  // robot time, over every life
  double banked_distance_m = 0.0;                  // distance of earlier lives (an agent restarts at 0)
  std::size_t lives = 0;
  std::size_t trips = 0;                           // in the trip log
  std::uint64_t crumbs = 0;                        // received by the monitor
  std::uint64_t rejected = 0;                      // samples of this robot the monitor rejected
  std::optional<OutsideMove> outside_move;         // the latest
  std::deque<MapPoint> crumbs_on_map;              // its crumbs within the window, in the reference's frame
  std::deque<MapPoint> poses_on_map;               // its believed poses, one per pose period
  std::uint64_t crumbs_placed = 0, poses_placed = 0;   // ever put on the map (a stream's cursor counts on them)
  double distance_m() const { return banked_distance_m + (status ? status->distance_m : 0.0); }
};

class TeamView {
 public:
  // As many robots as a team's DDS readers keep apart (deploy/dds/profiles.xml):
  // samples of robots beyond it, from logs that say otherwise, are ignored.
  static constexpr std::size_t kMaxRobots = 1024;

  explicit TeamView(FrameTracker frames = FrameTracker{}, MapLimits map = {})
      : frames_(std::move(frames)), map_(map) {}

  void on_status(const StatusRow& status, double wall_s);
  void on_trip(const TripRow& trip);
  // A crumb the robot dropped at `at` in its own frame, at its robot time t_s:
  // on the map once the robot's frame against the reference is known.
  void on_crumb(const std::string& robot, double t_s, const core::Vec2& at);
  void on_reject(const std::string& robot);   // counted only for a robot already seen

  const std::map<std::string, RobotView>& robots() const { return robots_; }
  const FrameTracker& frames() const { return frames_; }
  const std::vector<TripRow>& trips() const { return trips_; }
  // The latest robot time any robot reported: the team's run time so far.
  double robot_time() const { return robot_time_; }
  // Each robot's life for Table I: its first to last status, and its distance.
  std::vector<RobotLife> lives() const;
  TeamStats stats() const;
  std::uint64_t ignored() const { return ignored_; }   // samples of robots beyond kMaxRobots
  std::uint64_t unplaced_crumbs() const { return unplaced_; }   // crumbs of robots with no frame yet
  const MapLimits& map_limits() const { return map_; }
  // A position of the robot's own frame in the reference's; none before its frame is known.
  std::optional<core::Vec2> on_map(const std::string& robot, const core::Vec2& own) const;

 private:
  RobotView* robot(const std::string& name);   // nullptr: new, and no room
  std::map<std::string, RobotView> robots_;
  std::uint64_t ignored_ = 0;
  std::vector<TripRow> trips_;
  FrameTracker frames_;
  MapLimits map_;
  std::uint64_t unplaced_ = 0;
  double robot_time_ = 0.0;
};

struct ConsoleOptions {
  bool ansi = true;                       // redraw a table in place; otherwise one line per update
  bool colour = true;                     // the table colours OFFLINE, lost and stopped robots
  std::size_t width = 80;                 // terminal columns: the table drops its least needed columns to fit
  double note_for_s = 600.0;              // wall seconds a Place moved from outside stays noted
  double offline_after_s = 5.0;           // wall seconds without a status
  std::optional<double> optimal_trip_s;   // from --scenario: enables the efficiency
};

// The table (ansi) or one line. A robot is offline after offline_after_s
// without a status; one that explores (no trail to follow) or panics is lost.
std::string render_console(const TeamView& view, double wall_now_s, const ConsoleOptions& options);

}  // namespace lost::report
