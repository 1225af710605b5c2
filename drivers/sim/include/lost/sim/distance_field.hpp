#pragma once
// Euclidean distance from every cell to the nearest wall, precomputed once
// (Felzenszwalb and Huttenlocher's exact transform). It makes the
// simulator's hot paths cheap: a ray advances by the clearance it reads, and
// a body's collision check is one lookup.
#include <vector>

#include "lost/sim/map.hpp"

namespace lost::sim {

class DistanceField {
 public:
  explicit DistanceField(const OccupancyMap& map);

  // Metres from the centre of p's cell to the centre of the nearest wall cell;
  // 0 inside walls and outside the map.
  double at(const core::Vec2& p) const {
    const int c = map_->col_of(p.x()), r = map_->row_of(p.y());
    if (c < 0 || r < 0 || c >= map_->width() || r >= map_->height()) return 0.0;
    return dist_[map_->index(c, r)];
  }
  // A lower bound on the distance from p itself to any wall (not just cell centres).
  double clearance(const core::Vec2& p) const { return at(p) - slack_; }
  const OccupancyMap& map() const { return *map_; }

 private:
  const OccupancyMap* map_;
  double slack_;
  std::vector<float> dist_;
};

}  // namespace lost::sim
