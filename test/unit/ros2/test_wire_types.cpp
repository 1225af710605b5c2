#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "lost/ros2/convert.hpp"
#include "lost/ros2/wire_types.hpp"

using namespace lost;

namespace {
// A sample's CDR bytes, as a reader receives them.
template <class Generated, class Msg>
std::vector<std::uint8_t> bytes_of(Msg& m) {
  Generated type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  EXPECT_TRUE(type.serialize(&m, &payload));
  return {payload.data, payload.data + payload.length};
}
template <class Checked, class Msg>
bool take(std::vector<std::uint8_t> bytes, Checked& type, Msg& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, &out);
}
}  // namespace

// A real scan reads whole; the same bytes claiming a billion ranges, or with
// a bad encapsulation byte, are refused and counted, with nothing allocated
// for what they claim and no exception out of the reading thread.
TEST(Ros2WireTypes, AScanClaimingMoreRangesThanItsBytesIsRefusedAndCounted) {
  sensor_msgs::msg::dds_::LaserScan_ scan;
  scan.header().frame_id("laser");
  scan.range_max(8.0f);
  scan.ranges(std::vector<float>(360, 2.0f));
  const auto good = bytes_of<sensor_msgs::msg::dds_::LaserScan_PubSubType>(scan);
  ros2::LaserScanType type;
  sensor_msgs::msg::dds_::LaserScan_ out;
  ASSERT_TRUE(take(good, type, out));
  EXPECT_EQ(out.ranges().size(), 360u);
  EXPECT_EQ(type.refused(), 0u);

  // The ranges' count follows the header (4 + 8 + 4 + "laser\0" padded to 8) and 7 floats: offset 4 + 20 + 28.
  auto huge = good;
  const std::uint32_t billion = 1'000'000'000;
  std::memcpy(huge.data() + 4 + 20 + 28, &billion, 4);
  EXPECT_FALSE(take(huge, type, out));
  auto bad_encapsulation = good;
  bad_encapsulation[1] = 7;
  EXPECT_FALSE(take(bad_encapsulation, type, out));
  EXPECT_FALSE(take(std::vector<std::uint8_t>(good.begin(), good.begin() + 40), type, out));
  EXPECT_EQ(type.refused(), 3u);
}

TEST(Ros2WireTypes, AnOdometryReadsWholeAndATruncatedOneIsRefused) {
  nav_msgs::msg::dds_::Odometry_ odom;
  odom.child_frame_id("base_link");
  odom.pose().pose(ros2::pose3({{1.5, -0.25}, 0.3}));
  const auto good = bytes_of<nav_msgs::msg::dds_::Odometry_PubSubType>(odom);
  ros2::OdometryType type;
  nav_msgs::msg::dds_::Odometry_ out;
  ASSERT_TRUE(take(good, type, out));
  EXPECT_DOUBLE_EQ(out.pose().pose().position().x(), 1.5);
  EXPECT_FALSE(take(std::vector<std::uint8_t>(good.begin(), good.end() - 8), type, out));
  EXPECT_EQ(type.refused(), 1u);
}
