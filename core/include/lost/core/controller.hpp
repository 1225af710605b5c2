#pragma once
// The behaviour-based controller of the paper (III-C): Navigate and Panic.
// Pure: a laser scan, the Trail's heading hint and its own state in, (v, w) out.
// It never knows whether its body is simulated.
//
// Navigate finds the openings in the scan (directions in which a corridor as
// wide as the robot plus a margin is free for open_distance_m). With a hint
// it takes the opening nearest the hint's bearing and steers along it; with
// none it explores, keeping to the opening nearest its current way and
// choosing when a new opening appears (an intersection or a door): the
// opening least recently visited by the team (explore_by_memory; the
// robot's Trail holds its own crumbs and those it took from team-mates), at
// random among equals, or at random as in the paper (III-D). When the robot knows where
// its goal's Place lies (its own odometry: path integration), a share
// explore_toward_goal of the choices takes the opening nearest that bearing
// instead; the rest stay random, so a wall between robot and goal does not
// trap it.
// A hint or an exploring way behind the robot makes it turn in place, until
// it is nearly ahead. A hint the laser shows to lie beyond an obstacle while
// the robot faces it (a crumb in the next corridor, through a wall) is set
// aside for a few seconds, and the robot navigates on without it. But when
// no direction is open and yet some is free for detour_free (a robot
// coming the other way fills the middle of the corridor), the robot keeps
// its hint and takes the free direction nearest it, the right-hand one on a
// near-tie, so that two robots that meet head on both step to their right.
// Before it comes to that, a robot seen ahead (a short run of laser returns
// standing in front of what lies either side of it) within pass_look_ahead
// is passed on the right: the robot steers to leave that robot's centre
// pass_clearance to its left (or, when that robot is already well to its
// right, pass_clearance to its right). A team's trails both ways lie on one
// line; without this rule two robots on it met face to face, and one
// stepped into the wall (lost-sim, office, 24 seeds of 3 h: 278.8 trips per
// run, 268.0 without).
// Keeping right: the robot steers for a point keep_right to the right of the
// hint's crumb. A crumb of one Event is dropped by a robot going away from
// it and read by one going toward it, so each way's trail is laid by the
// other way's robots: with the offset, the two ways settle keep_right apart
// (the robots going each way drive keep_right to the right of the crumbs
// they read), and robots going opposite ways pass instead of meeting face
// to face on one line (lost-sim, office, seeds 1 to 48: 302.0 to 315.0
// trips per run, mean efficiency 88.1% to 91.95%; held-out seeds 49 to 96:
// 298.7 to 319.7, 87.1% to 93.3%).
// Going round a room: an explorer keeps to its way and holds each choice for
// explore_commit_s, so one that follows a room's walls can meet the door
// every lap a few seconds after its choice at the corner before, and never
// take it. When its heading has wound circling_turns one way while it
// drove (a leaky sum over circling_window_s, so a ring corridor's slow lap
// does not count, nor turning round on the spot), a new opening seen while
// it drives at half its cruise speed or more is a choice at once: the door.
// While it goes round, the memory is asked about each opening no farther
// along it than the laser's return: 3 m toward a small room's far wall
// lies outside the room, never visited, and a robot in a 5 m room at a
// corridor's end chose that way lap after lap over the corridor it came
// in by. Only then: while a robot explores, what lies beyond a wall is
// often the building's part yet unexplored (docs/experiments.md, "Going
// round a room's middle").
// At a dead end (no opening, and the way ahead shorter than
// dead_end_distance) the explorer turns round toward the side with more
// room. Another met on the way round (a door frame's edge) may change that
// side, a few times; then it keeps turning one way until a way opens, since
// in a wide corridor's end each side wall in turn looked like the dead end
// (lost-sim, corridors-4, seed 1, drift 0, pessimistic: one robot turned
// there for 2 h and kept the others from home, 7 trips; 67 with the rule).
// Turned right round with no way open (it came in through a gap narrower
// than an opening's corridor), it drives for the freest way it saw.
// Panic subsumes Navigate when anything is too close in front, or when the
// robot has made no progress for a while: it turns in place, away from the
// nearer obstacles, until there is room to navigate again. A disc can always
// turn in place, so Panic never drives blind.
#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <string_view>
#include <vector>

#include "lost/core/free_space.hpp"
#include "lost/core/geometry.hpp"

namespace lost::core {

// One laser scan, ranges in metres; a range >= range_max means no return.
struct ScanView {
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_max = 8.0;
  std::span<const float> ranges;
};

struct VelocityCommand {
  double v = 0.0;      // m/s
  double omega = 0.0;  // rad/s, counter-clockwise
};

enum class ControlState : std::uint8_t { explore, follow, turn, panic };
std::string_view to_string(ControlState s);

struct ControllerParams {
  double cruise_speed = 0.25;       // m/s: the paper's Navigate cruise speed and top speed
  double max_turn_rate = 1.2;       // rad/s
  // Speed against the bearing of the way: cruise up to full_speed_bearing (a
  // differential drive corrects small errors while it drives), then falling
  // linearly to 0 at stop_bearing.
  double full_speed_bearing = deg_to_rad(15.0);
  double stop_bearing = deg_to_rad(75.0);
  double body_radius = 0.25;        // m: Pioneer 2DX footprint as a disc
  double path_margin = 0.1;         // m: added to the radius for a free direction's corridor
  double open_distance = 2.0;       // m: a direction this free is an opening
  double open_hysteresis = 0.4;     // m: an open direction closes only this much below open_distance
  double dead_end_distance = 0.7;   // m: with no opening, drive on until the way ahead is this short
  double panic_gap = 0.08;          // m: obstacle this close to the body's edge, in front: Panic
  double clear_gap = 0.35;          // m: Panic ends when the front is this clear
  double wall_keep = 0.55;          // m: range below which a side wall pushes the robot away
  double behind_angle = deg_to_rad(100.0);   // a way beyond this bearing means turn in place
  double explore_commit_s = 8.0;    // s: after a choice, hold it this long
  bool explore_by_memory = true;    // true: the least recently visited opening; false: at random (III-D).
                                    // World suite, seeds 1-8: 151.7 / 154.5 trips per run at the paper's drifts /
                                    // drift 0, against 150.7 / 147.7 at random (docs/experiments.md)
  double explore_toward_goal = 0.5; // chance that a choice takes the opening nearest the goal's Place, when the
                                    // robot has one (path integration); 0 is III-D's pure random search.
                                    // lost-sim office, 24 seeds of 3 h: 0.5 made 263 trips per run, 0.8 made 261,
                                    // 0 made 247 (with the team's first drift estimate)
  double circling_turns = 1.5;      // turns: an explorer whose heading has wound this far (in a leaky sum over
                                    // circling_window_s) goes round a room; its choices are then not held (0: off)
  double circling_window_s = 120.0; // s: the leaky sum's time constant
  double explore_look_ahead = 3.0;  // m: where along an opening the explorer asks about visits
  double explore_same_visit_s = 20.0;   // s: visits this close in time count as equally old
  double stuck_time_s = 5.0;        // s: commanded forward but not moving this long: Panic
  double hint_min_distance = 0.3;   // m: a hint crumb nearer than this gives no bearing
  double turn_done_angle = deg_to_rad(30.0);   // a turn in place ends with the way this near ahead
  double blocked_hint_s = 6.0;      // s a hint beyond an obstacle is set aside
  double detour_free = 0.6;         // m: with no opening, a direction this free leads round what is in the way.
                                    // lost-sim office, drift 0, 8 seeds of 3 h: 293 trips (no detour: 220)
  double pass_clearance = 0.7;      // m: a robot ahead is passed with its centre this far to the left (0: off),
                                    // so that two that meet head on both keep to their right
  double pass_look_ahead = 2.5;     // m: how far ahead a robot is passed
  double keep_right = 0.5;          // m: a hint is steered for as if its crumb lay this far to its right (0: off).
                                    // lost-sim office, seeds 1-48 of 3 h: 315.0 trips per run, 302.0 without
  double detour_max_s = 8.0;        // s: a way round that finds no opening for this long meets a wall,
                                    // not a robot: the hint is then set aside as blocked
};

// What the explorer may ask about where the team has been: the robot time of
// the newest crumb near the point `ahead` metres along `bearing` (robot frame),
// or nothing if none is there. The Agent answers from its Trail.
class VisitMemory {
 public:
  virtual ~VisitMemory() = default;
  virtual std::optional<double> last_visit(double bearing, double ahead) const = 0;
};

struct ControlInput {
  double now = 0.0;                    // robot time (s)
  double heading = 0.0;                // heading in the robot's own frame (rad)
  double speed = 0.0;                  // measured forward speed (m/s)
  ScanView scan;
  std::optional<double> hint_heading;  // theta_T in the robot's frame (rad), if the Trail has one
  double hint_distance = 0.0;          // m to the hint's crumb
  const VisitMemory* memory = nullptr; // for the explorer's choices; none: choose at random
  std::optional<double> goal_heading;  // frame bearing (rad) to the goal's Place, if the robot has one
};

class Controller {
 public:
  Controller(ControllerParams params, std::uint32_t seed);

  VelocityCommand step(const ControlInput& in);
  ControlState state() const { return state_; }
  const ControllerParams& params() const { return p_; }

 private:
  struct Opening {
    double lo, hi;   // bearing interval (rad, robot frame)
    double gap(double bearing) const;   // 0 inside, else the angle to the nearer edge
  };
  void analyse(const ScanView& scan, double exact_within);
  double free_along(double bearing) const;
  double range_along(double bearing) const;   // the range on the beam nearest `bearing`; +inf off the scan
  std::optional<std::size_t> nearest_opening(double bearing) const;
  double steer_within(const Opening& o, double bearing) const;
  std::optional<double> detour(double bearing) const;
  void find_bodies(const ScanView& scan);
  double pass_bodies(double bearing) const;
  VelocityCommand drive_toward(double wanted);
  VelocityCommand turn_toward(double bearing);
  VelocityCommand panic(const ControlInput& in);
  std::size_t choose_opening(const ControlInput& in, bool circling);
  void wind(const ControlInput& in);   // adds the heading change since the last explore step to winding_

  ControllerParams p_;
  std::mt19937 rng_;
  ControlState state_ = ControlState::explore;

  // Per-scan analysis.
  std::vector<double> cos_, sin_;
  FanPoints points_;                       // scan points (returns only), as fan_ takes them
  std::vector<double> steps_;              // each beam's bearing in fan_'s steps from the first candidate
  std::vector<std::uint8_t> sectors_;      // each beam's BeamSector bits (controller.cpp)
  std::vector<double> candidate_;          // candidate bearings
  CorridorFan fan_;                        // their free distances
  std::vector<double> free_;               // free distance along each candidate
  std::vector<bool> is_open_, was_open_;   // per candidate, this scan and the last
  std::vector<Opening> openings_;
  std::vector<Vec2> bodies_;               // centres of robot-like obstacles, robot frame
  std::vector<double> range_;              // per beam: the range, range_max for no return (analyse)
  double front_min_ = 1e9, left_min_ = 1e9, right_min_ = 1e9;
  double left_space_ = 0.0, right_space_ = 0.0;
  double cached_min_ = 0.0, cached_inc_ = 0.0;

  // Behaviour state.
  double explore_heading_ = 0.0;           // frame heading the explorer keeps to
  double last_choice_time_ = -1e9;
  std::size_t last_opening_count_ = 1;
  double winding_ = 0.0;                   // the explorer's heading change, a leaky sum (rad)
  struct Wound {
    double heading, time;
  };
  std::optional<Wound> last_wound_;        // the heading and time of winding_'s last term
  double panic_until_ = -1e9, panic_min_until_ = -1e9;
  double panic_dir_ = 1.0;
  double stuck_since_ = -1.0;
  double turn_dir_ = 0.0;
  bool turning_ = false;
  struct RoundTurn {                       // the explorer turning round from dead ends
    bool active = false;
    int fires = 0;                         // dead ends met in a row
    double dir = 1.0;                      // +1: counter-clockwise
    double best_free = -1.0;               // the freest way seen meanwhile (m) and its frame heading
    double best_heading = 0.0;
    double squeeze_until = -1e9;           // robot time until which it squeezes out that way
  } round_;
  double ignore_hint_until_ = -1e9;
  double detour_since_ = -1.0;             // going round an obstacle since then
};

}  // namespace lost::core
