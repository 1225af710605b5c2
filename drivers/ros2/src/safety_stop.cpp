#include "lost/ros2/safety_stop.hpp"

#include <cstdio>

namespace lost::ros2 {

std::string SafetyStop::reason(double now) const {
  const bool odom_old = !(now - odom_ <= stale_after_);
  const bool scan_old = !(now - scan_ <= stale_after_);
  if (!odom_old && !scan_old) return "";
  char buf[96];
  std::snprintf(buf, sizeof buf, "no %s for over %g s",
                odom_old && scan_old ? "odometry and scans" : (odom_old ? "odometry" : "scans"), stale_after_);
  return buf;
}

}  // namespace lost::ros2
