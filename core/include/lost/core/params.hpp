#pragma once
// LOST parameters as plain structs with the paper's defaults. They are loaded
// and validated at the edge (sim/, robot_agent/); the core trusts them.
#include <cstddef>
#include <string>
#include <string_view>
#include <optional>

namespace lost::core {

// What a receiver does with a trail that shares fewer than two Places with its
// own (II-A.5).
enum class MergePolicy {
  optimistic,   // 2+ common Places: similarity; 1: translation only; 0: copy as-is (the paper's run)
  pessimistic,  // combine only with 2+ common Places
  none,         // the earlier system: never transform, always copy as-is; and a robot never corrects its
                // own frame either (no re-anchoring, no drift calibration: both work from Places, which
                // that system did not have). Breaks under drift.
};

std::string_view to_string(MergePolicy p);
std::optional<MergePolicy> merge_policy_from_string(std::string_view s);

// Limits on one received trail and on the transform it implies.
struct TrailLimits {
  std::size_t max_places = 16;       // matches lost.idl MAX_PLACES
  std::size_t max_crumbs = 16;       // matches lost.idl MAX_CRUMBS
  double max_coordinate_m = 1.0e6;   // |x|, |y| beyond this is not an odometric position
  double max_distance_s = 1.0e7;     // a crumb's d beyond this (116 days) is no time since an Event; a Trail
                                     // keeps d as a float, which holds this to a second
  double min_baseline_m = 2.0;       // common Places closer than this make the transform ill-conditioned
  double min_place_separation_m = 0.5;  // a sender's Places of two Events closer than this (under a
                                        // robot's width) are no experience but a lie: refused before any
                                        // transform, even one fit on a single common Place
  double max_abs_log_scale = 0.2;    // odometric frames differ in scale by a few percent, not 20%
};

struct LostParams {
  double crumb_period_s = 4.0;      // S: one temporary trail every S seconds while moving
  double decay_s = 720.0;           // a: crumbs older than this (since received) are destroyed. The paper's
                                    // 240 s was chosen for a 2-minute trip; a trail is whole only while its
                                    // first crumb outlives a trip, and trips in larger buildings take 5 to
                                    // 10 minutes. With drift taken out of frames, older crumbs stay good
                                    // (docs/experiments.md: the suite and the office at 10 deg/min)
  double read_radius_m = 1.5;       // r: a little more than S x cruise speed (1 m), so the trail is continuous
  double min_move_m = 0.2;          // "while moving": odometric travel since the last crumb
  bool crumb_per_event = false;     // the paper's future work: one crumb per known Event, not only the last
  bool reanchor = true;             // when an Event moves one of this robot's Places, carry its whole Trail
                                    // through the old-to-new Place similarity (II-C's "transform the local Trail")
  bool calibrate_drift = true;      // estimate this robot's systematic heading drift from Place revisits
                                    // and take it out of its odometry (see agent.hpp)
  bool recalibrate_path = true;     // apply each new drift estimate to the recorded path as well (agent.hpp)
  std::size_t place_mean_visits = 10;  // with drift calibration, a revisited Place is the mean of this many
                                    // visits on the re-summed path (1: the last visit, as in II-A.4)
  bool drift_from_team = true;      // optimistic policy (frames aligned at the start): on the first arrival at a
                                    // second Place, the drift that turns this robot's way there onto its
                                    // team-mates' (those that have closed a loop) is its first estimate,
                                    // before any revisit; or, if none had, when the first one does (agent.hpp)
  bool explore_by_team_goal = false;  // optimistic, before this robot has been at its goal: the explorer heads
                                    // for where team-mates say the goal is (agent.hpp; it uses the Places
                                    // drift_from_team keeps, so needs it). Off: it did not pay on the office
                                    // (docs/experiments.md)
  bool explore_to_team_trail = true;  // before this robot has been at its goal (and without
                                    // explore_by_team_goal): the explorer heads for the nearest crumb of the
                                    // team's trail to the goal, which then leads on (agent.hpp;
                                    // docs/experiments.md)
  double max_drift_deg_per_min = 20.0;  // estimates beyond this are implausible and ignored
  std::size_t max_trail_crumbs = 4'000'000;  // hard bound on one robot's Trail; the oldest go first
  MergePolicy policy = MergePolicy::optimistic;
  TrailLimits limits{};
};

}  // namespace lost::core
