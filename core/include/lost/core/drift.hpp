#pragma once
// Estimating a robot's systematic heading drift from its own path
// (LostParams::calibrate_drift; the Agent applies the estimate, agent.hpp).
// Pure functions of a PathHistory: nothing here changes the path.
//
// From loop closures (fit_loop_drift): each later visit of a Place closes a
// loop, which should land where the first visit in the history did. A
// heading that gains w per second turns the path between them by w (t - t0),
// so the rate that, taken out of the whole recorded path, best closes every
// loop is the estimate: a scan of rates, then a golden-section search. A long
// winding loop can close at more than one rate; of the rates that close every
// loop within the Events' 1 m radius, the one nearest the last estimate
// wins. Once a loop has closed the scan stays within a quarter turn of the
// last estimate; when no rate there closes the loops, that estimate was a
// wrong basin of an earlier, ambiguous loop (a first loop of 99 minutes at
// 10 deg/min settled on 6.5), and the scan covers every plausible rate. The
// estimate sharpens as the loops grow longer.
//
// From team-mates (fit_team_drift): before any loop closes, the robot's way
// from one Place to a second, as its drifting odometry measured it, should
// point the way team-mates that know the frame measured between the same
// Places; the rate that, taken out of the path, turns it so is the estimate.
#include <optional>
#include <span>

#include "lost/core/events.hpp"
#include "lost/core/path_history.hpp"

namespace lost::core {

struct Visit {
  EventId event;
  double t;   // robot time; the path history holds a keyframe there
};

struct LoopFit {
  double max_rate = 0.0;      // rad/s: no estimate beyond it
  double min_span_s = 0.0;    // the longest loop must be at least this long
  double last_rate = 0.0;     // the last estimate (0 before any): preferred among rates that close the loops
  bool last_from_loops = false;   // last_rate came from loop closures: scan near it first
};

// `visits`, oldest first, from robot time t0 on (the path's start). None when
// no loop is long enough or the best rate is beyond max_rate.
std::optional<double> fit_loop_drift(const PathHistory& path, double t0, std::span<const Visit> visits, const LoopFit& fit);

// The rate that turns the path's way from time `from` to time `to` onto
// `bearing` (rad, in the frame the path began in), within 2 degrees; none if
// no rate within max_rate does.
std::optional<double> fit_team_drift(const PathHistory& path, double t0, double from, double to, double bearing,
                                     double max_rate);

}  // namespace lost::core
