#pragma once
// Small hand-made worlds for tests: a wall-filled map with free rectangles carved out.
#include <vector>

#include "lost/sim/map.hpp"

namespace lost::sim::test {

struct Rect {
  double x0, y0, x1, y1;
};

inline OccupancyMap carve(double width_m, double height_m, std::vector<Rect> free_rects, double res = 0.05) {
  const int w = static_cast<int>(std::lround(width_m / res)), h = static_cast<int>(std::lround(height_m / res));
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(w) * h, 1);
  for (const Rect& r : free_rects)
    for (int row = static_cast<int>(std::lround(r.y0 / res)); row < std::lround(r.y1 / res); ++row)
      for (int col = static_cast<int>(std::lround(r.x0 / res)); col < std::lround(r.x1 / res); ++col)
        if (row >= 0 && col >= 0 && row < h && col < w) occ[static_cast<std::size_t>(row) * w + col] = 0;
  return OccupancyMap(w, h, res, core::Vec2{0.0, 0.0}, std::move(occ));
}

}  // namespace lost::sim::test
