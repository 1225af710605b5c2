#include "lost/rosbot/rosbot.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "lost/core/odometry.hpp"
#include "lost/ros2/convert.hpp"
#include "lost/ros2/geometry_msgsPubSubTypes.h"
#include "lost/ros2/nav_msgsPubSubTypes.h"
#include "lost/ros2/ros2_params.hpp"
#include "lost/ros2/rosgraph_msgsPubSubTypes.h"
#include "lost/ros2/sensor_msgsPubSubTypes.h"
#include "lost/ros2/std_msgsPubSubTypes.h"

namespace lost::rosbot {

namespace gm = geometry_msgs::msg::dds_;
namespace nm = nav_msgs::msg::dds_;
namespace sm = sensor_msgs::msg::dds_;
namespace stdm = std_msgs::msg::dds_;
using ros2::dds_topic;

namespace {
constexpr double kStep = 0.1;          // s of sim time per step: the World's, the odometry's and the laser's rate
constexpr double kWheelBase = 0.33;    // the core's (core::AgentConfig): the World's encoders count for it
}  // namespace

RosBot::RosBot(const RosBotConfig& config) : config_(config) {
  if (config_.ns.empty()) config_.ns = "/" + config_.robot;
  if (!ros2::is_ros_name(config_.ns, true)) throw std::runtime_error("namespace '" + config_.ns + "' is not a ROS namespace");
  auto scenario = sim::load_scenario(config_.scenario);
  if (!scenario) throw std::runtime_error(scenario.error().code.what());
  scenario_ = std::move(scenario).value();
  const sim::ScenarioRobot* spec = nullptr;
  std::string names;
  for (const auto& r : scenario_.robots) {
    if (r.name == config_.robot) spec = &r;
    names += (names.empty() ? "" : ", ") + r.name;
  }
  if (!spec) throw std::runtime_error(config_.scenario.string() + ": no robot '" + config_.robot + "' (it has " + names + ")");
  sim::LaserParams laser;
  laser.fov = config_.laser_fov_deg * std::numbers::pi / 180.0;
  laser.beams = config_.laser_beams;
  world_ = std::make_unique<sim::World>(scenario_.map, scenario_.places, sim::BodyParams{}, laser, config_.seed);
  const auto id = world_->add_body(spec->pose, spec->odometry);
  if (!id) throw std::runtime_error(config_.scenario.string() + ": robot '" + config_.robot + "' starts inside a wall");
  body_ = *id;
  world_->set_active(body_, true);
  world_->take_odometry(body_);
  for (const auto& p : world_->places())   // a robot that starts at a Place has not entered it
    inside_.push_back((world_->true_pose(body_).position - p.position).norm() <= p.radius);

  node_ = std::make_unique<ros2::Ros2Node>(
      ros2::NodeConfig{config_.ros_domain, config_.profiles_file, config_.participant_profile, "lost_rosbot_" + config_.robot});
  odom_writer_ = node_->add_writer(dds_topic(config_.ns, "odom"), new nm::Odometry_PubSubType(), "ros2_sensor_writer");
  scan_writer_ = node_->add_writer(dds_topic(config_.ns, "scan"), new sm::LaserScan_PubSubType(), "ros2_sensor_writer");
  clock_writer_ = node_->add_writer("rt/clock", new rosgraph_msgs::msg::dds_::Clock_PubSubType(), "ros2_sensor_writer");
  event_writer_ = node_->add_writer(dds_topic(config_.ns, "lost/event"), new stdm::String_PubSubType(), "ros2_event_writer");
  if (config_.stamped)
    cmd_reader_ = node_->add_reader(dds_topic(config_.ns, "cmd_vel"), new gm::TwistStamped_PubSubType(), "ros2_command_reader");
  else
    cmd_reader_ = node_->add_reader(dds_topic(config_.ns, "cmd_vel"), new gm::Twist_PubSubType(), "ros2_command_reader");
  spdlog::info("rosbot {} of {} on ROS domain {} as {}: {:.0f} degree laser of {} beams, time scale {}", config_.robot,
               config_.scenario.string(), config_.ros_domain, config_.ns, config_.laser_fov_deg, config_.laser_beams,
               config_.time_scale);
}

RosBot::~RosBot() { stop(); }

void RosBot::stop() {
  running_ = false;
  cv_.notify_all();
}

void RosBot::step(double now) {
  // The latest command; an old one stops the body.
  auto take_command = [&](double v, double omega) {
    if (!std::isfinite(v) || !std::isfinite(omega)) return;
    cmd_v_ = v;
    cmd_omega_ = omega;
    cmd_time_ = now;
  };
  if (config_.stamped) {
    gm::TwistStamped_ cmd;
    while (ros2::Ros2Node::take(cmd_reader_, cmd)) take_command(cmd.twist().linear().x(), cmd.twist().angular().z());
  } else {
    gm::Twist_ cmd;
    while (ros2::Ros2Node::take(cmd_reader_, cmd)) take_command(cmd.linear().x(), cmd.angular().z());
  }
  const bool fresh = now - cmd_time_ <= config_.cmd_timeout_s;
  world_->command(body_, fresh ? cmd_v_ : 0.0, fresh ? cmd_omega_ : 0.0);
  world_->step(kStep);
  const double t = now + kStep;

  core::Odometry odometry(kWheelBase, odom_pose_);
  odometry.integrate(world_->take_odometry(body_));
  odom_pose_ = odometry.pose();
  stdm::Header_ header;
  header.stamp(ros2::ros_time(t));
  header.frame_id(config_.ns.substr(1) + "/odom");
  nm::Odometry_ odom;
  odom.header(header);
  odom.child_frame_id(config_.ns.substr(1) + "/base_link");
  odom.pose().pose(ros2::pose3(odom_pose_));
  odom.twist().twist().linear().x(world_->true_speed(body_));
  ros2::Ros2Node::write(odom_writer_, odom);

  world_->scan(body_, ranges_);
  sm::LaserScan_ scan;
  header.frame_id(config_.ns.substr(1) + "/base_scan");
  scan.header(header);
  scan.angle_min(static_cast<float>(world_->laser_angle_min()));
  scan.angle_increment(static_cast<float>(world_->laser_increment()));
  scan.angle_max(static_cast<float>(world_->laser_angle_min() + world_->laser_increment() * (ranges_.size() - 1)));
  scan.scan_time(static_cast<float>(kStep));
  scan.range_min(0.02f);
  scan.range_max(static_cast<float>(world_->laser_params().range_max));
  scan.ranges().resize(ranges_.size());
  for (std::size_t i = 0; i < ranges_.size(); ++i)   // REP 117: +inf where nothing was hit
    scan.ranges()[i] = ranges_[i] >= world_->laser_params().range_max ? std::numeric_limits<float>::infinity() : ranges_[i];
  ros2::Ros2Node::write(scan_writer_, scan);

  rosgraph_msgs::msg::dds_::Clock_ clock;
  clock.clock(ros2::ros_time(t));
  ros2::Ros2Node::write(clock_writer_, clock);

  const auto& places = world_->places();
  const core::Vec2 at = world_->true_pose(body_).position;
  for (std::size_t i = 0; i < places.size(); ++i) {
    const bool in = (at - places[i].position).norm() <= places[i].radius;
    if (in && !inside_[i]) {
      stdm::String_ event;
      event.data(places[i].event);
      ros2::Ros2Node::write(event_writer_, event);
      spdlog::info("at {} ({:.1f} s)", places[i].event, t);
    }
    inside_[i] = in;
  }
}

void RosBot::run() {
  running_ = true;
  const auto start = std::chrono::steady_clock::now();
  double now = 0.0;
  while (running_) {
    step(now);
    now += kStep;
    const auto wake = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(now / config_.time_scale));
    std::unique_lock lock(mutex_);
    cv_.wait_until(lock, wake, [this] { return !running_.load(); });
  }
  world_->command(body_, 0.0, 0.0);
}

}  // namespace lost::rosbot
