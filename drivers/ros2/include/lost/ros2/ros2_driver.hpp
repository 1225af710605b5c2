#pragma once
// A Driver for a ROS 2 mobile base, spoken to over Fast DDS with ROS 2's
// conventions (no ROS installed): it reads nav_msgs/Odometry, a
// sensor_msgs/LaserScan and task Events (std_msgs/String), and writes
// cmd_vel. For RViz and Foxglove it shows the agent's trail (nav_msgs/Path
// on <ns>/lost/trail) and hint (geometry_msgs/PoseStamped on <ns>/lost/hint)
// in the base's odometry frame.
//
// Call order (drivers/driver.hpp): configure() creates the participant on
// ros_domain and every endpoint; activate() starts the reading thread and
// waits, up to first_input_wait, for odometry, a scan and (use_sim_time) a
// clock; read() and write() alternate; deactivate() writes a zero command
// and stops the thread.
//
// Safety stop: when the last odometry or scan arrived more than
// stale_after_s ago on the host's steady clock, write() sends zero instead
// of the command and health() says why, until both are fresh again. Host
// time, not the base's: a simulation that stopped also stops its clock.
//
// Threads: a reading thread waits on the node's WaitSet and takes every
// sample; read(), write() and show() are the control thread's; time(),
// health() and inject_event() may be called from any thread.
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "lost/drivers/driver.hpp"
#include "lost/ros2/odometry_increments.hpp"
#include "lost/ros2/ros2_node.hpp"
#include "lost/wire/checked_type.hpp"
#include "lost/ros2/ros2_params.hpp"
#include "lost/ros2/safety_stop.hpp"

namespace lost::ros2 {

class Ros2Driver : public drivers::Driver {
 public:
  // `wheel_base_m` is the core's: the motion is handed over as wheel increments.
  Ros2Driver(Ros2Params params, NodeConfig node, double wheel_base_m,
             std::chrono::milliseconds first_input_wait = std::chrono::seconds(30));
  ~Ros2Driver() override;

  std::optional<drivers::DriverFailure> configure() override;
  std::optional<drivers::DriverFailure> activate() override;
  drivers::BodyReading read() override;
  void write(const core::VelocityCommand& command, std::string_view goal) override;
  void deactivate() override;
  void inject_event(std::string event) override;
  double time() const override;
  drivers::BodyHealth health() const override;
  void show(const drivers::MindView& view) override;

 private:
  using Clock = std::chrono::steady_clock;
  void read_graph();
  double host_seconds() const;
  void send(double v, double omega);

  Ros2Params params_;
  NodeConfig node_config_;
  double wheel_base_;
  std::chrono::milliseconds first_input_wait_;
  Clock::time_point start_ = Clock::now();
  std::unique_ptr<Ros2Node> node_;
  std::vector<const wire::Refusals*> refusals_;   // the readers' checked types, owned by node_'s participant
  Ros2Node::Writer* cmd_writer_ = nullptr;
  Ros2Node::Writer* path_writer_ = nullptr;
  Ros2Node::Writer* hint_writer_ = nullptr;
  Ros2Node::Reader* odom_reader_ = nullptr;
  Ros2Node::Reader* scan_reader_ = nullptr;
  Ros2Node::Reader* clock_reader_ = nullptr;
  Ros2Node::Reader* event_reader_ = nullptr;

  // Shared with the reading thread, under mutex_.
  mutable std::mutex mutex_;
  OdometryIncrements odometry_;
  core::Pose2 base_pose_{};                  // the base's latest odometry pose, in its odom frame
  std::string odom_frame_ = "odom";
  drivers::LaserScan latest_scan_;
  bool fresh_scan_ = false;
  SafetyStop safety_{params_.stale_after_s};   // arrivals, in host seconds
  std::vector<std::string> events_;
  std::uint64_t scans_rejected_ = 0, events_rejected_ = 0, safety_stops_ = 0, clock_restarts_ = 0;
  double clock_offset_ = 0.0;                // added to rt/clock after a restart of the simulation
  std::string stop_reason_;
  std::atomic<double> sim_time_{0.0};
  std::atomic<bool> have_clock_{false};

  drivers::LaserScan scan_;                  // the control thread's copy, valid until the next read()
  std::atomic<bool> running_{false};
  bool active_ = false;
  std::thread reader_;
};

}  // namespace lost::ros2
