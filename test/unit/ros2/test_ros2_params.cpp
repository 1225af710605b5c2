#include <gtest/gtest.h>

#include <cmath>

#include "lost/ros2/ros2_params.hpp"
#include "lost/ros2/safety_stop.hpp"

using namespace lost;

TEST(Ros2Names, TopicsFollowRmwFastrtps) {
  EXPECT_EQ(ros2::dds_topic("/tanis", "cmd_vel"), "rt/tanis/cmd_vel");
  EXPECT_EQ(ros2::dds_topic("", "odom"), "rt/odom");
  EXPECT_EQ(ros2::dds_topic("/fleet/tanis", "lost/event"), "rt/fleet/tanis/lost/event");
}

TEST(Ros2Names, ValidAndInvalid) {
  EXPECT_TRUE(ros2::is_ros_name("/tanis", true));
  EXPECT_TRUE(ros2::is_ros_name("/fleet/robot_1", true));
  EXPECT_TRUE(ros2::is_ros_name("lost/event", false));
  for (const char* bad : {"", "/", "tanis", "//a", "/a/", "/1a", "/a b", "/a-b", "/a/2b"}) EXPECT_FALSE(ros2::is_ros_name(bad, true)) << bad;
  for (const char* bad : {"", "/cmd_vel", "cmd vel", "a//b", "b/", "9lives", "~/x"}) EXPECT_FALSE(ros2::is_ros_name(bad, false)) << bad;
}

TEST(Ros2Params, DefaultsAreValidAndEachBadKeyIsNamed) {
  EXPECT_FALSE(ros2::check(ros2::Ros2Params{}));
  auto key_of = [](auto change) {
    ros2::Ros2Params p;
    change(p);
    const auto e = ros2::check(p);
    return e ? e->key : std::string("none");
  };
  EXPECT_EQ(key_of([](auto& p) { p.ros_domain = 233; }), "ros_domain");
  EXPECT_EQ(key_of([](auto& p) { p.ns = "tanis"; }), "namespace");
  EXPECT_EQ(key_of([](auto& p) { p.cmd_vel = "/cmd_vel"; }), "cmd_vel");
  EXPECT_EQ(key_of([](auto& p) { p.scan = ""; }), "scan");
  EXPECT_EQ(key_of([](auto& p) { p.stale_after_s = 0.0; }), "stale_after_s");
  EXPECT_EQ(key_of([](auto& p) { p.max_speed_m_s = std::nan(""); }), "max_speed_m_s");
  EXPECT_EQ(key_of([](auto& p) { p.max_turn_rad_s = 100.0; }), "max_turn_rad_s");
}

TEST(SafetyStop, StopsWhenEitherInputIsOldAndNotBeforeBothArrived) {
  ros2::SafetyStop stop(0.5);
  EXPECT_EQ(stop.reason(0.0), "no odometry and scans for over 0.5 s");
  stop.odometry_arrived(10.0);
  EXPECT_EQ(stop.reason(10.1), "no scans for over 0.5 s");
  stop.scan_arrived(10.1);
  EXPECT_EQ(stop.reason(10.4), "");
  EXPECT_EQ(stop.reason(10.5), "");
  EXPECT_EQ(stop.reason(10.55), "no odometry for over 0.5 s");
  EXPECT_EQ(stop.reason(10.7), "no odometry and scans for over 0.5 s");
  stop.odometry_arrived(10.7);
  stop.scan_arrived(10.7);
  EXPECT_EQ(stop.reason(10.8), "");   // fresh again: it moves
}
