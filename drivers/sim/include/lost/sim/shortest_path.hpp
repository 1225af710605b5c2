#pragma once
// The physical best: the shortest path between two points for a disc of a
// given radius, used to state efficiency (optimal trip time = length / cruise
// speed). A shortest path in a polygonal domain bends only at convex corners,
// so this is Dijkstra over the visibility graph of the start, the goal and the
// convex corners of the region where the disc fits: the any-angle optimum,
// up to the map's resolution.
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

// The paper's optimum for a task: each leg's shortest path over the cruise
// speed, averaged over the legs. Nothing when a leg has no path.
std::optional<double> optimal_trip_s(const Scenario& scenario, const DistanceField& field, double radius,
                                     double cruise_speed);

}  // namespace lost::sim
