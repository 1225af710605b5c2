#include "lost/ros2/convert.hpp"

#include <cmath>

namespace lost::ros2 {

double seconds(const bi::Time_& t) { return static_cast<double>(t.sec()) + 1e-9 * static_cast<double>(t.nanosec()); }

bi::Time_ ros_time(double s) {
  bi::Time_ t;
  if (!std::isfinite(s) || s <= 0.0) return t;
  const double whole = std::floor(std::min(s, 2147483647.0));
  t.sec(static_cast<int32_t>(whole));
  t.nanosec(static_cast<uint32_t>(std::min(999'999'999.0, std::round((s - whole) * 1e9))));
  return t;
}

core::Pose2 planar(const gm::Pose_& pose) {
  const auto& q = pose.orientation();
  const double yaw = std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
  return core::Pose2{{pose.position().x(), pose.position().y()}, yaw};
}

gm::Pose_ pose3(const core::Pose2& pose) {
  gm::Pose_ p;
  p.position().x(pose.position.x());
  p.position().y(pose.position.y());
  p.orientation().z(std::sin(0.5 * pose.theta));
  p.orientation().w(std::cos(0.5 * pose.theta));
  return p;
}

RawScan raw_scan(const sensor_msgs::msg::dds_::LaserScan_& scan) {
  return RawScan{scan.angle_min(), scan.angle_increment(), scan.range_min(), scan.range_max(), scan.ranges()};
}

}  // namespace lost::ros2
