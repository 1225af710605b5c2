#pragma once
// Settings of a ROS 2 base (the agent config's `driver:` block with
// `kind: ros2`), with their defaults. Loaded and checked at the edge
// (robot_agent/agent_config.cpp, lost-rosbot's command line) by check().
#include <optional>
#include <string>

namespace lost::ros2 {

struct Ros2Params {
  int ros_domain = 0;               // ROS_DOMAIN_ID of the robot's ROS 2 graph, 0-232
  std::string ns;                   // ROS namespace of the base, "/tanis"; empty: none
  std::string cmd_vel = "cmd_vel";  // topic names, relative to the namespace
  bool stamped = false;             // geometry_msgs/TwistStamped instead of Twist (Jazzy, TurtleBot 4)
  std::string odom = "odom";
  std::string scan = "scan";
  std::string events = "lost/event";
  bool use_sim_time = false;        // the clock is rt/clock, not the host's steady clock
  double stale_after_s = 0.5;       // odometry or scans older than this (host time) stop the base
  double max_speed_m_s = 0.5;       // limits of this base; commands are clipped to them
  double max_turn_rad_s = 1.5;
};

// The first thing wrong with `p`, naming the key, or nothing.
struct ParamError {
  std::string key;      // e.g. "namespace"
  std::string message;
};
std::optional<ParamError> check(const Ros2Params& p);

// Whether `name` is a valid ROS 2 name: tokens of letters, digits and '_',
// not starting with a digit, joined by single '/'. `absolute` allows (and
// then requires) one leading '/'.
bool is_ros_name(const std::string& name, bool absolute);

// The DDS topic of a ROS name relative to the namespace, as rmw_fastrtps
// names it: "rt" + "/tanis" + "/" + "cmd_vel" = "rt/tanis/cmd_vel".
std::string dds_topic(const std::string& ns, const std::string& relative);

}  // namespace lost::ros2
