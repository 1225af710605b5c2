#pragma once
// Plane geometry shared by the whole core: points, poses, angle arithmetic.
#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace lost::core {

using Vec2 = Eigen::Vector2d;

// A pose in some frame: position (m) and heading (rad, counter-clockwise from +x).
struct Pose2 {
  Vec2 position{0.0, 0.0};
  double theta = 0.0;
};

// Wraps an angle into (-pi, pi].
inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

constexpr double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

inline bool is_finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace lost::core
