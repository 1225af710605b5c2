#include "lost/ros2/ros2_driver.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "lost/core/odometry.hpp"
#include "lost/core/events.hpp"
#include "lost/ros2/convert.hpp"
#include "lost/ros2/geometry_msgsPubSubTypes.h"
#include "lost/ros2/nav_msgsPubSubTypes.h"
#include "lost/ros2/rosgraph_msgsPubSubTypes.h"
#include "lost/ros2/sensor_msgsPubSubTypes.h"
#include "lost/ros2/std_msgsPubSubTypes.h"
#include "lost/ros2/wire_types.hpp"

namespace lost::ros2 {

namespace nm = nav_msgs::msg::dds_;
namespace sm = sensor_msgs::msg::dds_;
namespace stdm = std_msgs::msg::dds_;

namespace {
// A frame id from the network, kept only when it is a plain ROS frame name.
bool plain_frame(const std::string& f) {
  return !f.empty() && f.size() <= 64 &&
         std::all_of(f.begin(), f.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/'; });
}
}  // namespace

Ros2Driver::Ros2Driver(Ros2Params params, NodeConfig node, double wheel_base_m, std::chrono::milliseconds first_input_wait)
    : params_(std::move(params)),
      node_config_(std::move(node)),
      wheel_base_(wheel_base_m),
      first_input_wait_(first_input_wait),
      odometry_(params_.max_speed_m_s, params_.max_turn_rad_s) {}

Ros2Driver::~Ros2Driver() { deactivate(); }

std::optional<drivers::DriverFailure> Ros2Driver::configure() {
  if (auto e = check(params_)) return drivers::DriverFailure{drivers::DriverError::bad_config, "driver." + e->key + ": " + e->message};
  node_config_.domain = params_.ros_domain;
  try {
    node_ = std::make_unique<Ros2Node>(node_config_);
    const auto& ns = params_.ns;
    if (params_.stamped)
      cmd_writer_ = node_->add_writer(dds_topic(ns, params_.cmd_vel), new gm::TwistStamped_PubSubType(), "ros2_command_writer");
    else
      cmd_writer_ = node_->add_writer(dds_topic(ns, params_.cmd_vel), new gm::Twist_PubSubType(), "ros2_command_writer");
    path_writer_ = node_->add_writer(dds_topic(ns, "lost/trail"), new nm::Path_PubSubType(), "ros2_view_writer");
    hint_writer_ = node_->add_writer(dds_topic(ns, "lost/hint"), new gm::PoseStamped_PubSubType(), "ros2_view_writer");
    // Checked types (wire_types.hpp); the participant owns them, refusals_ reads their counts while it lives.
    auto checked = [&](auto* type) {
      refusals_.push_back(type);
      return type;
    };
    refusals_.clear();
    odom_reader_ = node_->add_reader(dds_topic(ns, params_.odom), checked(new OdometryType()), "ros2_sensor_reader");
    scan_reader_ = node_->add_reader(dds_topic(ns, params_.scan), checked(new LaserScanType()), "ros2_sensor_reader");
    event_reader_ = node_->add_reader(dds_topic(ns, params_.events), checked(new StringType()), "ros2_event_reader");
    if (params_.use_sim_time) clock_reader_ = node_->add_reader("rt/clock", checked(new ClockType()), "ros2_sensor_reader");
  } catch (const std::exception& e) {
    node_.reset();
    return drivers::DriverFailure{drivers::DriverError::device, e.what()};
  }
  return std::nullopt;
}

std::optional<drivers::DriverFailure> Ros2Driver::activate() {
  if (!node_) return drivers::DriverFailure{drivers::DriverError::lifecycle, "activate() before a successful configure()"};
  running_ = true;
  reader_ = std::thread([this] { read_graph(); });
  const auto until = Clock::now() + first_input_wait_;
  auto missing = [&] {
    std::lock_guard lock(mutex_);
    std::string m;
    if (!safety_.has_odometry()) m += " odometry on " + dds_topic(params_.ns, params_.odom);
    if (!safety_.has_scan()) m += " scans on " + dds_topic(params_.ns, params_.scan);
    if (params_.use_sim_time && !have_clock_) m += " a clock on rt/clock";
    return m;
  };
  std::string m;
  while (!(m = missing()).empty() && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (!m.empty()) {
    deactivate();
    return drivers::DriverFailure{drivers::DriverError::device,
                                  "no" + m + " within " + std::to_string(first_input_wait_.count() / 1000) + " s (ROS domain " +
                                      std::to_string(params_.ros_domain) + ")"};
  }
  std::lock_guard lock(mutex_);
  odometry_.take();   // motion before the agent starts is not the agent's
  events_.clear();
  active_ = true;
  return std::nullopt;
}

double Ros2Driver::host_seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

double Ros2Driver::time() const { return params_.use_sim_time ? sim_time_.load() : host_seconds(); }

void Ros2Driver::read_graph() {
  nm::Odometry_ odom;
  sm::LaserScan_ scan;
  stdm::String_ event;
  rosgraph_msgs::msg::dds_::Clock_ clock;
  while (running_) {
    node_->wait(std::chrono::milliseconds(50));
    const double now = host_seconds();
    std::lock_guard lock(mutex_);
    while (Ros2Node::take(clock_reader_, clock)) {
      // The agent's clock never runs backwards: a simulation that restarts
      // from 0 continues from where the last one stopped.
      const double t = seconds(clock.clock()) + clock_offset_;
      if (have_clock_ && t < sim_time_.load() - OdometryIncrements::kRestart) {
        clock_offset_ += sim_time_.load() - t;
        ++clock_restarts_;
        spdlog::warn("rt/clock went back {:.1f} s: the simulation restarted? time goes on from {:.1f} s", sim_time_.load() - t,
                     sim_time_.load());
      } else if (t > sim_time_.load()) {
        sim_time_ = t;
      }
      have_clock_ = true;
    }
    while (Ros2Node::take(odom_reader_, odom)) {
      // Bases that leave the stamp empty are timed by arrival.
      const double stamp = odom.header().stamp().sec() == 0 && odom.header().stamp().nanosec() == 0 ? now : seconds(odom.header().stamp());
      const core::Pose2 pose = planar(odom.pose().pose());
      const OdomVerdict v = odometry_.add(stamp, pose);
      const OdomCounters& c = odometry_.counters();
      // The first of each fault and every 100th after it: a faulty base must not flood the log.
      if (v == OdomVerdict::not_finite) {
        if (c.not_finite % 100 == 1)
          spdlog::warn("{}: odometry with a non-finite pose or stamp dropped ({} so far)", dds_topic(params_.ns, params_.odom),
                       c.not_finite);
        continue;
      }
      if (v == OdomVerdict::jump && c.jumps % 100 == 1)
        spdlog::warn("odometry jumped to ({:.2f}, {:.2f}): a reset? taken as the new reference ({} so far)", pose.position.x(),
                     pose.position.y(), c.jumps);
      if (v == OdomVerdict::backwards && c.backwards % 100 == 1)
        spdlog::warn("odometry stamp went back: the base restarted? taken as the new reference ({} so far)", c.backwards);
      if (v == OdomVerdict::repeated) continue;
      base_pose_ = pose;
      if (plain_frame(odom.header().frame_id())) odom_frame_ = odom.header().frame_id();
      safety_.odometry_arrived(now);
    }
    while (Ros2Node::take(scan_reader_, scan)) {
      if (auto why = adapt_scan(raw_scan(scan), latest_scan_)) {
        if (scans_rejected_++ % 100 == 0)
          spdlog::warn("{}: scan rejected: {} ({} so far)", dds_topic(params_.ns, params_.scan), *why, scans_rejected_);
        continue;
      }
      fresh_scan_ = true;
      safety_.scan_arrived(now);
    }
    while (Ros2Node::take(event_reader_, event)) {
      if (!core::is_plain_name(event.data())) {
        if (events_rejected_++ % 100 == 0)
          spdlog::warn("{}: an Event that is not a plain name rejected ({} so far)", dds_topic(params_.ns, params_.events),
                       events_rejected_);
        continue;
      }
      if (events_.size() < 64) events_.push_back(event.data());
    }
  }
}

drivers::BodyReading Ros2Driver::read() {
  drivers::BodyReading r;
  if (!active_) return r;
  r.time = time();
  std::lock_guard lock(mutex_);
  const Motion m = odometry_.take();
  r.odometry = core::wheel_increment_for(m.forward, m.turn, wheel_base_);
  if (fresh_scan_) {
    scan_ = latest_scan_;
    fresh_scan_ = false;
  }
  r.scan = &scan_;
  r.events = std::move(events_);
  events_.clear();
  return r;
}

void Ros2Driver::send(double v, double omega) {
  gm::Twist_ twist;
  twist.linear().x(v);
  twist.angular().z(omega);
  if (!params_.stamped) {
    Ros2Node::write(cmd_writer_, twist);
    return;
  }
  gm::TwistStamped_ stamped;
  stamped.header().stamp(ros_time(time()));
  stamped.header().frame_id("base_link");
  stamped.twist(twist);
  Ros2Node::write(cmd_writer_, stamped);
}

void Ros2Driver::write(const core::VelocityCommand& command, std::string_view) {
  if (!active_) return;
  std::string why;
  {
    std::lock_guard lock(mutex_);
    why = safety_.reason(host_seconds());
    if (why != stop_reason_) {
      if (!why.empty()) {
        if (stop_reason_.empty()) ++safety_stops_;
        // Again when the reason grows ("no odometry", then "no odometry and scans"): the log names every stale input.
        spdlog::warn("safety stop: {}", why);
      } else {
        spdlog::info("inputs fresh again: moving");
      }
      stop_reason_ = why;
    }
  }
  if (!why.empty() || !std::isfinite(command.v) || !std::isfinite(command.omega)) {
    send(0.0, 0.0);
    return;
  }
  send(std::clamp(command.v, -params_.max_speed_m_s, params_.max_speed_m_s),
       std::clamp(command.omega, -params_.max_turn_rad_s, params_.max_turn_rad_s));
}

void Ros2Driver::deactivate() {
  if (active_) send(0.0, 0.0);
  active_ = false;
  running_ = false;
  if (reader_.joinable()) reader_.join();
}

void Ros2Driver::inject_event(std::string event) {
  std::lock_guard lock(mutex_);
  if (events_.size() < 64) events_.push_back(std::move(event));
}

drivers::BodyHealth Ros2Driver::health() const {
  std::lock_guard lock(mutex_);
  const OdomCounters& c = odometry_.counters();
  drivers::BodyHealth h;
  h.stop_reason = stop_reason_;
  std::uint64_t undecodable = 0;
  if (node_)
    for (const wire::Refusals* r : refusals_) undecodable += r->refused();
  for (const auto& [name, count] : {std::pair<const char*, std::uint64_t>{"odom_not_finite", c.not_finite},
                                    {"odom_backwards", c.backwards}, {"odom_jump", c.jumps},
                                    {"scan_rejected", scans_rejected_}, {"event_rejected", events_rejected_},
                                    {"clock_restart", clock_restarts_}, {"safety_stop", safety_stops_},
                                    {"undecodable", undecodable}})
    if (count > 0) h.faults.emplace_back(name, count);
  return h;
}

void Ros2Driver::show(const drivers::MindView& view) {
  if (!active_) return;
  core::Pose2 base;
  std::string frame;
  {
    std::lock_guard lock(mutex_);
    base = base_pose_;
    frame = odom_frame_;
  }
  // The agent's frame drifts apart from the base's odometry: map its belief
  // onto the base's pose now, so what RViz shows is right around the robot.
  const double rot = core::wrap_angle(base.theta - view.pose.theta);
  const double c = std::cos(rot), s = std::sin(rot);
  auto to_odom = [&](const core::Vec2& p) {
    const core::Vec2 d = p - view.pose.position;
    return core::Vec2{base.position.x() + c * d.x() - s * d.y(), base.position.y() + s * d.x() + c * d.y()};
  };
  stdm::Header_ header;
  header.stamp(ros_time(time()));
  header.frame_id(frame);
  if (view.hint) {
    gm::PoseStamped_ hint;
    hint.header(header);
    const core::Vec2 h = to_odom(*view.hint);
    hint.pose(pose3({h, std::atan2(h.y() - base.position.y(), h.x() - base.position.x())}));
    Ros2Node::write(hint_writer_, hint);
  }
  nm::Path_ path;
  path.header(header);
  core::Vec2 from = base.position;
  for (const core::Vec2& p : view.trail) {
    const core::Vec2 q = to_odom(p);
    gm::PoseStamped_ pose;
    pose.header(header);
    pose.pose(pose3({q, std::atan2(q.y() - from.y(), q.x() - from.x())}));
    path.poses().push_back(pose);
    from = q;
  }
  Ros2Node::write(path_writer_, path);
}

}  // namespace lost::ros2
