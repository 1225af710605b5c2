#pragma once
// Cheap angles for choosing candidates, never for answers: WallEdges::cast
// picks the beams an edge may cover with these, widened by more than their
// error, and then tests each picked beam exactly. libm's atan2 and remainder
// were over half of a scan's time on a noisy SLAM map.

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lost::sim {

// atan2(y, x) to within 2e-5 rad (a minimax polynomial for atan on [0, 1]); 0 at the origin.
inline double rough_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  if (ax == 0.0 && ay == 0.0) return 0.0;
  const double a = std::min(ax, ay) / std::max(ax, ay), a2 = a * a;
  double r = a * (0.9998660 + a2 * (-0.3302995 + a2 * (0.1801410 + a2 * (-0.0851330 + a2 * 0.0208351))));
  if (ay > ax) r = std::numbers::pi / 2 - r;
  if (x < 0.0) r = std::numbers::pi - r;
  return y < 0.0 ? -r : r;
}

// An angle within (-3 pi, 3 pi) brought into [-pi, pi] by one turn at most.
inline double rough_wrap(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  return a > std::numbers::pi ? a - kTwoPi : (a < -std::numbers::pi ? a + kTwoPi : a);
}

}  // namespace lost::sim
