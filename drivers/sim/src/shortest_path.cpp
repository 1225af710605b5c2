#include "lost/sim/shortest_path.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace lost::sim {

using core::Vec2;

namespace {
struct Free {
  const DistanceField& field;
  double radius;
  bool at(const Vec2& p) const { return field.clearance(p) >= radius; }
  bool cell(int c, int r) const {
    const auto& m = field.map();
    return c >= 0 && r >= 0 && c < m.width() && r < m.height() && at(m.center_of(c, r));
  }
  // Line of sight for the disc, sphere-traced; one cell of slack, since
  // corners are cell centres and the segment between two of them may graze.
  bool segment(const Vec2& a, const Vec2& b) const {
    const double res = field.map().resolution();
    const double len = (b - a).norm();
    if (len == 0.0) return true;
    const Vec2 dir = (b - a) / len;
    for (double t = 0.0;;) {
      const double room = field.clearance(a + std::min(t, len) * dir) - (radius - res);
      if (room < 0.0) return false;
      if (t >= len) return true;
      t += std::max(room, 0.5 * res);
    }
  }
};

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// A* over the visibility graph of nodes (nodes[0] the start, nodes[1] the
// goal), trying only labels whose length plus the straight line on to the
// goal is below bound.
std::optional<PathResult> search_within(const std::vector<Vec2>& nodes, const Free& free, double bound) {
  const Vec2& goal = nodes[1];
  std::vector<double> dist(nodes.size(), kUnbounded);
  std::vector<int> parent(nodes.size(), -1);
  std::vector<char> done(nodes.size(), 0);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[0] = 0.0;
  open.push({(goal - nodes[0]).norm(), 0});
  while (!open.empty()) {
    const std::size_t u = open.top().second;
    open.pop();
    if (done[u]) continue;
    done[u] = 1;
    if (u == 1) break;
    for (std::size_t v = 1; v < nodes.size(); ++v) {
      if (done[v]) continue;
      const double via = dist[u] + (nodes[v] - nodes[u]).norm();
      if (via >= dist[v]) continue;
      const double estimate = via + (goal - nodes[v]).norm();   // A*: the straight line is a lower bound
      if (estimate >= bound || !free.segment(nodes[u], nodes[v])) continue;
      dist[v] = via;
      parent[v] = static_cast<int>(u);
      open.push({estimate, v});
    }
  }
  if (!done[1]) return std::nullopt;
  PathResult out;
  out.length = dist[1];
  for (int i = 1; i >= 0; i = parent[static_cast<std::size_t>(i)]) out.waypoints.push_back(nodes[static_cast<std::size_t>(i)]);
  std::reverse(out.waypoints.begin(), out.waypoints.end());
  return out;
}
}  // namespace

std::optional<PathResult> shortest_path(const DistanceField& field, const Vec2& start, const Vec2& goal,
                                        double radius) {
  const Free free{field, radius};
  if (!free.at(start) || !free.at(goal)) return std::nullopt;
  const OccupancyMap& map = field.map();

  // Nodes: start, goal, then every convex corner of the free region (a free
  // cell whose diagonal neighbour is blocked while both cells beside it are free).
  std::vector<Vec2> nodes{start, goal};
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c) {
      if (!free.cell(c, r)) continue;
      for (const auto& [dc, dr] : {std::pair{1, 1}, {1, -1}, {-1, 1}, {-1, -1}})
        if (!free.cell(c + dc, r + dr) && free.cell(c + dc, r) && free.cell(c, r + dr)) {
          nodes.push_back(map.center_of(c, r));
          break;
        }
    }

  // A path within a bound: labels whose straight-line estimate reaches it are
  // never tried, so the sight lines tested are those inside an ellipse around
  // start and goal. Every node of a shorter path stays inside it, and A*
  // expands the same nodes in the same order, so a path found is the one an
  // unbounded search finds. Without one, the bound grows; the last has none.
  // An ellipse's area grows about as its stretch squared, so each stretch is
  // about 1.4 times the one before: a failed try costs half the next.
  const double straight = (goal - start).norm();
  for (const double stretch : {1.25, 1.75, 2.5, 3.5, 5.0, 7.0, kUnbounded})
    if (auto path = search_within(nodes, free, stretch * straight + 1.0); path || stretch == kUnbounded) return path;
  return std::nullopt;
}

std::optional<double> optimal_trip_s(const Scenario& scenario, const DistanceField& field, double radius,
                                     double cruise_speed, const ForEachLeg& for_each) {
  const std::size_t legs = scenario.task.size();
  std::vector<std::optional<PathResult>> paths(legs);
  const auto find = [&](std::size_t i) {
    const auto& from = scenario.task[(i + legs - 1) % legs];
    paths[i] = shortest_path(field, scenario.place(from)->position, scenario.place(scenario.task[i])->position, radius);
  };
  if (for_each)
    for_each(legs, find);
  else
    for (std::size_t i = 0; i < legs; ++i) find(i);
  double sum = 0.0;
  for (const auto& path : paths) {
    if (!path) return std::nullopt;
    sum += path->length / cruise_speed;
  }
  return sum / static_cast<double>(legs);
}

}  // namespace lost::sim
