// Writes fuzz_ros2_msgs's seed corpus (test/fuzz/corpus/ros2_msgs): real
// samples serialized with the generated type support, the first byte choosing
// the type (0 Odometry, 1 LaserScan). Run once when idl/ros2 changes:
//   build-fuzz/bin/make_ros2_seeds test/fuzz/corpus
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

#include "lost/ros2/convert.hpp"
#include "lost/ros2/nav_msgsPubSubTypes.h"
#include "lost/ros2/sensor_msgsPubSubTypes.h"

namespace {
template <class Type, class Msg>
void save(const std::filesystem::path& file, Msg& m, char kind) {
  Type type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  if (!type.serialize(&m, &payload)) throw std::runtime_error("cannot serialize " + file.string());
  std::ofstream out(file, std::ios::binary);
  out << kind;
  out.write(reinterpret_cast<const char*>(payload.data), payload.length);
}
sensor_msgs::msg::dds_::LaserScan_ laser(double fov_deg, int beams, double start_deg, float range_min) {
  sensor_msgs::msg::dds_::LaserScan_ s;
  s.header().stamp(lost::ros2::ros_time(12.5));
  s.header().frame_id("laser");
  s.angle_min(static_cast<float>(start_deg * std::numbers::pi / 180.0));
  s.angle_increment(static_cast<float>(fov_deg / (beams - 1) * std::numbers::pi / 180.0));
  s.angle_max(s.angle_min() + s.angle_increment() * static_cast<float>(beams - 1));
  s.range_min(range_min);
  s.range_max(8.0f);
  for (int i = 0; i < beams; ++i) s.ranges().push_back(i % 7 == 0 ? INFINITY : 0.5f + 0.01f * static_cast<float>(i % 300));
  return s;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_ros2_seeds CORPUS_DIR\n");
    return 2;
  }
  const std::filesystem::path dir = std::filesystem::path(argv[1]) / "ros2_msgs";
  std::filesystem::create_directories(dir);
  nav_msgs::msg::dds_::Odometry_ odom;
  odom.header().stamp(lost::ros2::ros_time(12.5));
  odom.header().frame_id("odom");
  odom.child_frame_id("base_link");
  odom.pose().pose(lost::ros2::pose3({{1.5, -0.25}, 0.3}));
  save<nav_msgs::msg::dds_::Odometry_PubSubType>(dir / "odometry", odom, '\0');
  auto hokuyo = laser(270.0, 720, -135.0, 0.02f);
  save<sensor_msgs::msg::dds_::LaserScan_PubSubType>(dir / "scan_hokuyo", hokuyo, '\1');
  auto lds = laser(359.0, 360, 0.0, 0.0f);
  save<sensor_msgs::msg::dds_::LaserScan_PubSubType>(dir / "scan_lds", lds, '\1');
  auto sick = laser(180.0, 361, -90.0, 0.05f);
  save<sensor_msgs::msg::dds_::LaserScan_PubSubType>(dir / "scan_sick", sick, '\1');
  return 0;
}
