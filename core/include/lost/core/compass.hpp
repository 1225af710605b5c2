#pragma once
// WallCompass: heading from the walls a laser sees. Most buildings are built
// on right angles, so most of the straight walls a robot sees run along one of
// two perpendicular directions that stay put in the building. The robot notes
// the dominant one (modulo a quarter turn) in its own frame at its first scan
// with enough straight wall, and from then on, every period_s, turns its
// heading by gain times the mean angle that brings the straight walls it sees
// back onto that direction. It is the robot's own frame that it holds;
// nothing is shared and no map is kept.
//
// Only walls within window_rad of the direction count: a wing built at
// another angle, a diagonal shelf or a heading that has already erred further
// than that gives no fix, so the compass can only pull a heading that is
// nearly right back to right. And the walls that count must agree with each
// other (their errors spread by at most max_spread_rad) and be at least
// min_share of all the straight wall in view: a round hall or a cave cut into
// straight pieces has some in any window, and they would pull the heading at
// random.
//
// The fixes also measure the drift: each adds fix / rate_window_s to a rate
// that is taken out of the heading every step, so the heading keeps right
// through a hall or a stretch of clutter with no straight wall to fix on.
// While turning faster than max_turn_rad_s there is no fix: a scan stamped a
// few hundredths of a second off its odometry would read the turn as error.
//
// Call order: once per control step, after the odometry step,
//   heading += compass.step(scan, heading, turn_rate, now, dt);
// The Agent leaves drift calibration from loop closures to the compass once
// the compass has noted its direction (agent.hpp).
#include <optional>
#include <vector>

#include "lost/core/controller.hpp"

namespace lost::core {

struct CompassParams {
  bool enabled = true;
  double period_s = 1.0;          // s between fixes
  double gain = 0.5;              // fraction of the measured error taken out at a fix
  double window_rad = 0.14;       // walls within this of the direction (mod a quarter turn) count (8 deg)
  double min_wall_m = 2.0;        // m of agreeing straight wall a fix needs
  double min_share = 0.4;         // ... and at least this share of the straight wall in view
  double max_spread_rad = 0.05;   // rad: the agreeing walls' errors spread (weighted SD) no more than this (3 deg)
  double segment_m = 0.5;         // m: the straight pieces a scan is cut into
  double max_residual_m = 0.02;   // m RMS off its fitted line: a piece with more is not straight
  double max_turn_rad_s = 0.3;    // rad/s: turning faster, no fix
  double rate_window_s = 120.0;   // s: a fix adds fix / rate_window_s to the drift rate (0: no rate)
};

class WallCompass {
 public:
  explicit WallCompass(CompassParams params) : p_(params) {}

  // The heading correction (rad) for the `dt` s up to robot time `now`, for a
  // robot that believes it faces `heading`, turns at `turn_rate` (rad/s) and
  // sees `scan`: the drift rate's share, plus a fix when one is due and the
  // scan shows enough agreeing wall.
  double step(const ScanView& scan, double heading, double turn_rate, double now, double dt);

  // The fix alone (rad) at `now`; none when none is due or the scan shows too
  // little agreeing wall. step() calls it.
  std::optional<double> fix(const ScanView& scan, double heading, double now);

  // The building's direction in this robot's frame (rad, in [0, pi/2)), once noted.
  std::optional<double> direction() const { return direction_; }
  // The drift rate the fixes have measured (rad/s), taken out every step.
  double rate() const { return rate_; }

  // A straight piece of wall: its direction in the robot's frame (rad) and its length (m).
  struct Piece {
    double angle;
    double length;
  };
  // Cuts a scan into straight pieces (exposed for tests).
  void pieces_of(const ScanView& scan, std::vector<Piece>& out);

 private:
  // The length-weighted mean error of the pieces within the window of
  // `direction` for a robot facing `heading`, if they are enough and agree.
  std::optional<double> agreeing_error(double heading, double direction) const;

  CompassParams p_;
  std::optional<double> direction_;
  double next_fix_ = -1e300;
  double rate_ = 0.0;
  std::vector<Piece> pieces_;
  std::vector<double> cos_, sin_;   // of each beam's angle, for the scan geometry last seen
  double table_min_ = 0.0, table_inc_ = 0.0;
};

}  // namespace lost::core
