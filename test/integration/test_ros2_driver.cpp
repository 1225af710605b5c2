// The ROS 2 driver against a base played in this process on its own ROS
// domain: the driver's lifecycle, odometry and Events in, commands out
// (clipped, zero when its inputs go stale and on deactivate), and the trail
// and hint it shows for RViz.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <future>
#include <thread>

#include "lost/ros2/convert.hpp"
#include "lost/ros2/geometry_msgsPubSubTypes.h"
#include "lost/ros2/nav_msgsPubSubTypes.h"
#include "lost/ros2/ros2_driver.hpp"
#include "lost/ros2/sensor_msgsPubSubTypes.h"
#include "lost/ros2/std_msgsPubSubTypes.h"

using namespace lost;
using namespace std::chrono_literals;
namespace gm = geometry_msgs::msg::dds_;
namespace nm = nav_msgs::msg::dds_;
namespace sm = sensor_msgs::msg::dds_;

namespace {
constexpr double kWheelBase = 0.33;

// A ROS 2 base under namespace /itest: odometry and a 180-degree scan, read cmd_vel.
struct FakeBase {
  ros2::Ros2Node node;
  ros2::Ros2Node::Writer* odom;
  ros2::Ros2Node::Writer* scan;
  ros2::Ros2Node::Writer* events;
  ros2::Ros2Node::Reader* cmd;
  ros2::Ros2Node::Reader* path;
  ros2::Ros2Node::Reader* hint;
  double t = 50.0, x = 0.0;
  bool stamped;
  FakeBase(int domain, bool stamped_cmd)
      : node(ros2::NodeConfig{domain, LOST_DDS_PROFILES, "ros2_participant_local", "fake_base"}), stamped(stamped_cmd) {
    odom = node.add_writer("rt/itest/odom", new nm::Odometry_PubSubType(), "ros2_sensor_writer");
    scan = node.add_writer("rt/itest/scan", new sm::LaserScan_PubSubType(), "ros2_sensor_writer");
    events = node.add_writer("rt/itest/lost/event", new std_msgs::msg::dds_::String_PubSubType(), "ros2_event_writer");
    if (stamped)
      cmd = node.add_reader("rt/itest/cmd_vel", new gm::TwistStamped_PubSubType(), "ros2_command_reader");
    else
      cmd = node.add_reader("rt/itest/cmd_vel", new gm::Twist_PubSubType(), "ros2_command_reader");
    path = node.add_reader("rt/itest/lost/trail", new nm::Path_PubSubType(), "ros2_event_reader");
    hint = node.add_reader("rt/itest/lost/hint", new gm::PoseStamped_PubSubType(), "ros2_event_reader");
  }
  // One period of 20 ms: the base moved `dx` east (heading 0) and scanned.
  void tick(double dx = 0.0) {
    t += 0.02;
    x += dx;
    nm::Odometry_ o;
    o.header().stamp(ros2::ros_time(t));
    o.header().frame_id("odom");
    o.pose().pose(ros2::pose3(core::Pose2{{x, 1.0}, 0.0}));
    ros2::Ros2Node::write(odom, o);
    sm::LaserScan_ s;
    s.header().stamp(ros2::ros_time(t));
    s.angle_min(static_cast<float>(-M_PI / 2));
    s.angle_increment(static_cast<float>(M_PI / 360));
    s.range_min(0.05f);
    s.range_max(10.0f);
    s.ranges().assign(361, 3.0f);
    ros2::Ros2Node::write(scan, s);
  }
  void ticks_for(std::chrono::milliseconds d, double dx = 0.0) {
    for (auto until = std::chrono::steady_clock::now() + d; std::chrono::steady_clock::now() < until;) {
      tick(dx);
      std::this_thread::sleep_for(20ms);
    }
  }
  // The latest command the base received within `wait`, as (v, omega).
  std::optional<std::pair<double, double>> last_command(std::chrono::milliseconds wait = 1000ms) {
    std::optional<std::pair<double, double>> got;
    for (auto until = std::chrono::steady_clock::now() + wait; std::chrono::steady_clock::now() < until && !got;) {
      node.wait(50ms);
      if (stamped) {
        gm::TwistStamped_ c;
        while (ros2::Ros2Node::take(cmd, c)) got = {c.twist().linear().x(), c.twist().angular().z()};
      } else {
        gm::Twist_ c;
        while (ros2::Ros2Node::take(cmd, c)) got = {c.linear().x(), c.angular().z()};
      }
    }
    return got;
  }
};

ros2::Ros2Params params(int domain, bool stamped = false) {
  ros2::Ros2Params p;
  p.ros_domain = domain;
  p.ns = "/itest";
  p.stamped = stamped;
  return p;
}
ros2::NodeConfig node_config() { return ros2::NodeConfig{0, LOST_DDS_PROFILES, "ros2_participant_local", "driver"}; }

// driver.activate(), while `base` publishes as a live base does.
std::optional<drivers::DriverFailure> activate_with(ros2::Ros2Driver& driver, FakeBase& base) {
  auto activation = std::async(std::launch::async, [&] { return driver.activate(); });
  while (activation.wait_for(20ms) != std::future_status::ready) base.tick();
  base.ticks_for(200ms);
  return activation.get();
}
}  // namespace

TEST(Ros2Driver, FailsToActivateNamingWhatNeverArrived) {
  ros2::Ros2Driver driver(params(81), node_config(), kWheelBase, 1000ms);
  ASSERT_FALSE(driver.configure());
  const auto failure = driver.activate();
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->code, drivers::DriverError::device);
  EXPECT_NE(failure->message.find("odometry on rt/itest/odom"), std::string::npos) << failure->message;
  EXPECT_NE(failure->message.find("scans on rt/itest/scan"), std::string::npos) << failure->message;
}

TEST(Ros2Driver, RefusesABadConfigNamingTheKey) {
  ros2::Ros2Params p = params(81);
  p.ns = "no-slash";
  ros2::Ros2Driver driver(p, node_config(), kWheelBase);
  const auto failure = driver.configure();
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->code, drivers::DriverError::bad_config);
  EXPECT_NE(failure->message.find("driver.namespace"), std::string::npos);
}

TEST(Ros2Driver, DrivesTheBaseAndHoldsItStillWhileItsInputsAreStale) {
  FakeBase base(82, false);
  ros2::Ros2Driver driver(params(82), node_config(), kWheelBase, 10000ms);
  ASSERT_FALSE(driver.configure());
  ASSERT_FALSE(activate_with(driver, base));

  driver.read();   // what came before
  base.ticks_for(500ms, 0.002);   // 0.1 m/s east, straight
  const drivers::BodyReading r = driver.read();
  const double forward = 0.5 * (r.odometry.left + r.odometry.right);
  EXPECT_GT(forward, 0.03);
  EXPECT_LT(forward, 0.07);
  EXPECT_NEAR(r.odometry.left, r.odometry.right, 1e-9);   // no turn
  ASSERT_NE(r.scan, nullptr);
  EXPECT_EQ(r.scan->ranges.size(), 361u);
  EXPECT_FLOAT_EQ(r.scan->ranges[180], 3.0f);

  driver.write({2.0, -5.0}, "source");   // beyond the base's 0.5 m/s and 1.5 rad/s
  auto cmd = base.last_command();
  ASSERT_TRUE(cmd);
  EXPECT_DOUBLE_EQ(cmd->first, 0.5);
  EXPECT_DOUBLE_EQ(cmd->second, -1.5);
  EXPECT_TRUE(driver.health().stop_reason.empty());

  std::this_thread::sleep_for(700ms);   // the base goes quiet
  driver.write({0.2, 0.1}, "source");
  cmd = base.last_command();
  ASSERT_TRUE(cmd);
  EXPECT_EQ(*cmd, std::make_pair(0.0, 0.0)) << "a safety stop sends zero";
  drivers::BodyHealth h = driver.health();
  EXPECT_EQ(h.stop_reason, "no odometry and scans for over 0.5 s");
  ASSERT_FALSE(h.faults.empty());
  EXPECT_EQ(h.faults.back(), std::make_pair(std::string("safety_stop"), std::uint64_t{1}));

  base.ticks_for(200ms);
  driver.write({0.2, 0.1}, "source");
  cmd = base.last_command();
  ASSERT_TRUE(cmd);
  EXPECT_DOUBLE_EQ(cmd->first, 0.2);
  EXPECT_TRUE(driver.health().stop_reason.empty());

  driver.deactivate();
  cmd = base.last_command();
  ASSERT_TRUE(cmd);
  EXPECT_EQ(*cmd, std::make_pair(0.0, 0.0)) << "deactivate sends zero";
}

TEST(Ros2Driver, AResetOfTheBasesOdometryIsNoWildIncrement) {
  FakeBase base(83, true);
  ros2::Ros2Driver driver(params(83, true), node_config(), kWheelBase, 10000ms);
  ASSERT_FALSE(driver.configure());
  base.x = 25.0;
  ASSERT_FALSE(activate_with(driver, base));
  driver.read();
  base.x = 0.0;   // the base's driver restarted
  base.ticks_for(300ms);
  const drivers::BodyReading r = driver.read();
  EXPECT_NEAR(r.odometry.left, 0.0, 1e-9);
  EXPECT_NEAR(r.odometry.right, 0.0, 1e-9);
  bool counted = false;
  for (const auto& [name, n] : driver.health().faults) counted |= name == "odom_jump" && n == 1;
  EXPECT_TRUE(counted);
  driver.write({0.1, 0.0}, "home");
  const auto cmd = base.last_command();   // TwistStamped
  ASSERT_TRUE(cmd);
  EXPECT_DOUBLE_EQ(cmd->first, 0.1);
}

TEST(Ros2Driver, TakesEventsAndShowsTheTrailAndHintInTheOdometryFrame) {
  FakeBase base(84, false);
  ros2::Ros2Driver driver(params(84), node_config(), kWheelBase, 10000ms);
  ASSERT_FALSE(driver.configure());
  ASSERT_FALSE(activate_with(driver, base));
  driver.read();
  for (const char* e : {"source", "not a name"}) {
    std_msgs::msg::dds_::String_ s;
    s.data(e);
    ros2::Ros2Node::write(base.events, s);
  }
  driver.inject_event("home");
  std::vector<std::string> events;
  for (int i = 0; i < 50 && events.size() < 2; ++i) {
    base.tick();
    std::this_thread::sleep_for(20ms);
    for (auto& e : driver.read().events) events.push_back(e);
  }
  EXPECT_EQ(events.size(), 2u);
  EXPECT_NE(std::find(events.begin(), events.end(), "source"), events.end());
  EXPECT_NE(std::find(events.begin(), events.end(), "home"), events.end());

  // The agent believes it is at (5, 5) facing north; the base's odometry says (x, 1) facing east.
  drivers::MindView view;
  view.pose = core::Pose2{{5.0, 5.0}, M_PI / 2};
  view.hint = core::Vec2{5.0, 7.0};                           // 2 m ahead
  view.trail = {core::Vec2{5.0, 7.0}, core::Vec2{4.0, 8.0}};  // then 1 m left
  std::optional<nm::Path_> path;
  std::optional<gm::PoseStamped_> hint;
  for (int i = 0; i < 50 && (!path || !hint); ++i) {
    driver.show(view);
    base.node.wait(50ms);
    nm::Path_ p;
    gm::PoseStamped_ h;
    while (ros2::Ros2Node::take(base.path, p)) path = p;
    while (ros2::Ros2Node::take(base.hint, h)) hint = h;
  }
  ASSERT_TRUE(path && hint);
  EXPECT_EQ(hint->header().frame_id(), "odom");
  EXPECT_NEAR(hint->pose().position().x(), base.x + 2.0, 1e-9);   // ahead of the base is east
  EXPECT_NEAR(hint->pose().position().y(), 1.0, 1e-9);
  ASSERT_EQ(path->poses().size(), 2u);
  EXPECT_NEAR(path->poses()[1].pose().position().x(), base.x + 3.0, 1e-9);
  EXPECT_NEAR(path->poses()[1].pose().position().y(), 2.0, 1e-9);   // left of east is north
  bool counted = false;
  for (const auto& [name, n] : driver.health().faults) counted |= name == "event_rejected" && n == 1;
  EXPECT_TRUE(counted);
}
