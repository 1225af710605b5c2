#include "lost/core/odometry.hpp"

#include <cmath>

namespace lost::core {

void Odometry::integrate(const WheelIncrement& inc) {
  const double ds = 0.5 * (inc.left + inc.right);
  const double dtheta = (inc.right - inc.left) / wheel_base_;
  // Midpoint heading: exact for constant curvature to second order.
  const double mid = pose_.theta + 0.5 * dtheta;
  pose_.position += ds * Vec2{std::cos(mid), std::sin(mid)};
  pose_.theta = wrap_angle(pose_.theta + dtheta);
  odometer_ += std::abs(ds);
  last_ds_ = ds;
}

WheelIncrement wheel_increment_for(double ds, double dtheta, double wheel_base_m) {
  return {ds - 0.5 * dtheta * wheel_base_m, ds + 0.5 * dtheta * wheel_base_m};
}

}  // namespace lost::core
