#pragma once
// The type support of the ROS 2 messages the driver reads, checked against
// hostile bytes as the LOST messages are (lost/wire/checked_type.hpp): a
// LaserScan whose bytes claim a billion ranges, or an encapsulation byte that
// fastcdr throws on, is "not a sample", dropped and counted, never an
// allocation of gigabytes or an exception in the reading thread.
#include <cstddef>
#include <cstdint>

#include "lost/ros2/nav_msgsPubSubTypes.h"
#include "lost/ros2/rosgraph_msgsPubSubTypes.h"
#include "lost/ros2/sensor_msgsPubSubTypes.h"
#include "lost/ros2/std_msgsPubSubTypes.h"
#include "lost/ros2/scan_adapter.hpp"
#include "lost/wire/checked_type.hpp"

namespace lost::ros2 {

// Whether CDR bytes of the type fit in themselves: strings and sequences no
// longer than the bytes left (and a scan no longer than kMaxInputBeams).
bool odometry_within_bounds(const std::uint8_t* data, std::size_t size);
bool laser_scan_within_bounds(const std::uint8_t* data, std::size_t size);
bool string_within_bounds(const std::uint8_t* data, std::size_t size);
bool clock_within_bounds(const std::uint8_t* data, std::size_t size);

using OdometryType = wire::Checked<nav_msgs::msg::dds_::Odometry_PubSubType, odometry_within_bounds>;
using LaserScanType = wire::Checked<sensor_msgs::msg::dds_::LaserScan_PubSubType, laser_scan_within_bounds>;
using StringType = wire::Checked<std_msgs::msg::dds_::String_PubSubType, string_within_bounds>;
using ClockType = wire::Checked<rosgraph_msgs::msg::dds_::Clock_PubSubType, clock_within_bounds>;

}  // namespace lost::ros2
