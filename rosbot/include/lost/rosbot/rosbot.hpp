#pragma once
// lost-rosbot's one role: a ROS 2 robot in a box. One robot of a scenario,
// simulated alone in its World, exposed as a ROS 2 base the way a Gazebo or
// a real base exposes itself: it reads geometry_msgs/Twist (or TwistStamped)
// on <ns>/cmd_vel and publishes nav_msgs/Odometry on <ns>/odom (its own
// wheel odometry, drifting with the scenario's errors), sensor_msgs/LaserScan
// on <ns>/scan, rosgraph_msgs/Clock on /clock and, when the body enters a
// Place, std_msgs/String with the Place's Event on <ns>/lost/event (a dock
// sensor: once per entry, whatever the robot seeks).
//
//   RosBot bot(config);   // throws std::runtime_error with a message on failure
//   bot.run();            // blocks: 10 Hz of sim time, time_scale times faster than the wall
//   bot.stop();           // from another thread (main's signal wait)
//
// A command older than cmd_timeout_s of sim time stops the body, as a base's
// controller does (diff_drive_controller's cmd_vel_timeout).
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>

#include "lost/ros2/ros2_node.hpp"
#include "lost/sim/scenario.hpp"
#include "lost/sim/world.hpp"

namespace lost::rosbot {

struct RosBotConfig {
  std::filesystem::path scenario;
  std::string robot;                 // which robot of the scenario
  std::string ns;                    // ROS namespace; default "/<robot>"
  int ros_domain = 0;
  double time_scale = 1.0;           // sim time per wall time
  bool stamped = false;              // TwistStamped on cmd_vel
  double laser_fov_deg = 180.0;      // the laser: field of view and beams
  int laser_beams = 361;
  double cmd_timeout_s = 0.5;
  std::uint64_t seed = 1;
  std::string profiles_file;
  std::string participant_profile = "ros2_participant";
};

class RosBot {
 public:
  explicit RosBot(const RosBotConfig& config);
  ~RosBot();
  void run();
  void stop();

 private:
  void step(double now);

  RosBotConfig config_;
  sim::Scenario scenario_;
  std::unique_ptr<sim::World> world_;
  sim::BodyId body_ = 0;
  std::unique_ptr<ros2::Ros2Node> node_;
  ros2::Ros2Node::Writer* odom_writer_ = nullptr;
  ros2::Ros2Node::Writer* scan_writer_ = nullptr;
  ros2::Ros2Node::Writer* clock_writer_ = nullptr;
  ros2::Ros2Node::Writer* event_writer_ = nullptr;
  ros2::Ros2Node::Reader* cmd_reader_ = nullptr;
  core::Pose2 odom_pose_{};            // integrated wheel odometry, in the base's odom frame
  double odometer_ = 0.0;
  double cmd_v_ = 0.0, cmd_omega_ = 0.0, cmd_time_ = -1e9;
  std::vector<bool> inside_;           // per Place: the body is within its radius
  std::vector<float> ranges_;
  std::atomic<bool> running_{false};
  std::mutex mutex_;
  std::condition_variable cv_;
};

}  // namespace lost::rosbot
