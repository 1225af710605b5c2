#pragma once
// The physical best: the shortest path between two points for a disc of a
// given radius, used to state efficiency (optimal trip time = length / cruise
// speed). A shortest path in a polygonal domain bends only at convex corners,
// so this is Dijkstra over the visibility graph of the start, the goal and the
// convex corners of the region where the disc fits: the any-angle optimum,
// up to the map's resolution. The search tries sight lines only within an
// ellipse around start and goal, widened until it holds a path, which is
// then the same path as without one: on a SLAM map a third of the sight
// lines or fewer.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "lost/sim/distance_field.hpp"
#include "lost/sim/scenario.hpp"

namespace lost::sim {

struct PathResult {
  double length = 0.0;               // m
  std::vector<core::Vec2> waypoints; // smoothed, from start to goal
};

// Nothing when either end is not free for the disc or no path exists.
std::optional<PathResult> shortest_path(const DistanceField& field, const core::Vec2& start,
                                        const core::Vec2& goal, double radius);

// Runs f(i) for every i in [0, n), on as many threads as it likes, and
// returns once all have returned.
using ForEachLeg = std::function<void(std::size_t n, const std::function<void(std::size_t)>& f)>;

// The paper's optimum for a task: each leg's shortest path over the cruise
// speed, averaged over the legs. Nothing when a leg has no path. The legs are
// found through for_each (one after another when it is empty) and summed in
// task order, so the answer is the same however they ran: on a SLAM map a
// leg costs a large share of a run's set-up.
std::optional<double> optimal_trip_s(const Scenario& scenario, const DistanceField& field, double radius,
                                     double cruise_speed, const ForEachLeg& for_each = {});

}  // namespace lost::sim
