#pragma once
// The one conversion between ROS 2 messages (lost/ros2/*.h, generated) and
// the Driver's and core's types. No generated type goes past drivers/ros2.
#include "lost/core/geometry.hpp"
#include "lost/ros2/geometry_msgs.h"
#include "lost/ros2/sensor_msgs.h"
#include "lost/ros2/scan_adapter.hpp"

namespace lost::ros2 {

namespace gm = geometry_msgs::msg::dds_;
namespace bi = builtin_interfaces::msg::dds_;

double seconds(const bi::Time_& t);
bi::Time_ ros_time(double seconds);   // negative or non-finite: 0

// The planar pose of a 3-D pose: position x, y and the yaw of the quaternion
// (NaN in, NaN out: the caller checks).
core::Pose2 planar(const gm::Pose_& pose);
gm::Pose_ pose3(const core::Pose2& pose);

// A view of the scan's fields and ranges (valid while `scan` lives).
RawScan raw_scan(const sensor_msgs::msg::dds_::LaserScan_& scan);

}  // namespace lost::ros2
