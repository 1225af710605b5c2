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

  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(nodes.size(), inf);
  std::vector<int> parent(nodes.size(), -1);
  std::vector<char> done(nodes.size(), 0);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[0] = 0.0;
  open.push({(goal - start).norm(), 0});
  while (!open.empty()) {
    const std::size_t u = open.top().second;
    open.pop();
    if (done[u]) continue;
    done[u] = 1;
    if (u == 1) break;
    for (std::size_t v = 1; v < nodes.size(); ++v) {
      if (done[v]) continue;
      const double via = dist[u] + (nodes[v] - nodes[u]).norm();
      if (via >= dist[v] || !free.segment(nodes[u], nodes[v])) continue;
      dist[v] = via;
      parent[v] = static_cast<int>(u);
      open.push({via + (goal - nodes[v]).norm(), v});   // A*: the straight line is a lower bound
    }
  }
  if (!done[1]) return std::nullopt;

  PathResult out;
  out.length = dist[1];
  for (int i = 1; i >= 0; i = parent[static_cast<std::size_t>(i)]) out.waypoints.push_back(nodes[static_cast<std::size_t>(i)]);
  std::reverse(out.waypoints.begin(), out.waypoints.end());
  return out;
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
