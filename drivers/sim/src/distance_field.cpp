#include "lost/sim/distance_field.hpp"

#include <cmath>
#include <limits>

namespace lost::sim {

namespace {
// 1-D squared distance transform of f (Felzenszwalb & Huttenlocher 2012).
void transform_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  constexpr double inf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    if (f[q] == inf && f[v[k]] == inf) continue;
    double s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (s <= z[k]) {
      --k;
      s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = f[v[k]] == inf ? inf : (q - v[k]) * (q - v[k]) + f[v[k]];
  }
}
}  // namespace

DistanceField::DistanceField(const OccupancyMap& map)
    : map_(&map), slack_(map.resolution() * std::sqrt(2.0)) {
  const int w = map.width(), h = map.height();
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Pad by one cell so the map's edge counts as a wall.
  const int pw = w + 2, ph = h + 2;
  std::vector<double> grid(static_cast<std::size_t>(pw) * ph, inf);
  for (int r = -1; r <= h; ++r)
    for (int c = -1; c <= w; ++c)
      if (map.occupied(c, r)) grid[static_cast<std::size_t>(r + 1) * pw + (c + 1)] = 0.0;

  const int n = std::max(pw, ph);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int c = 0; c < pw; ++c) {   // columns
    f.resize(ph); d.resize(ph);
    for (int r = 0; r < ph; ++r) f[r] = grid[static_cast<std::size_t>(r) * pw + c];
    transform_1d(f, d, v, z);
    for (int r = 0; r < ph; ++r) grid[static_cast<std::size_t>(r) * pw + c] = d[r];
  }
  for (int r = 0; r < ph; ++r) {   // rows
    f.resize(pw); d.resize(pw);
    for (int c = 0; c < pw; ++c) f[c] = grid[static_cast<std::size_t>(r) * pw + c];
    transform_1d(f, d, v, z);
    for (int c = 0; c < pw; ++c) grid[static_cast<std::size_t>(r) * pw + c] = d[c];
  }
  dist_.resize(static_cast<std::size_t>(w) * h);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      dist_[map.index(c, r)] =
          static_cast<float>(std::sqrt(grid[static_cast<std::size_t>(r + 1) * pw + (c + 1)]) * map.resolution());
}

}  // namespace lost::sim
