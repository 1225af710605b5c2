// Fuzz target 5: the bytes of the ROS 2 driver's samples (the first byte
// chooses): nav_msgs/Odometry into the driver's odometry increments, and
// sensor_msgs/LaserScan through the scan adapter, each through the checked
// type support the driver registers (ros2/wire_types.hpp). An increment is
// finite and within what the base can move; an adapted scan is the
// controller's layout with finite ranges within the cap.
#include <cmath>

#include "fuzz_files.hpp"
#include "fuzz_wire.hpp"
#include "lost/ros2/convert.hpp"
#include "lost/ros2/odometry_increments.hpp"
#include "lost/ros2/wire_types.hpp"

namespace {
constexpr double kSpeed = 0.5, kTurn = 1.5;   // the driver's default limits
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool scan = data[0] % 2 == 1;
  ++data;
  --size;
  static lost::ros2::OdometryIncrements odometry(kSpeed, kTurn);
  if (!scan) {
    nav_msgs::msg::dds_::Odometry_ m;
    if (!lost::fuzz::deserialize<lost::ros2::OdometryType>(data, size, m)) return 0;
    odometry.add(lost::ros2::seconds(m.header().stamp()), lost::ros2::planar(m.pose().pose()));
    const auto motion = odometry.take();
    using I = lost::ros2::OdometryIncrements;
    LOST_FUZZ_ASSERT(std::isfinite(motion.forward) && std::isfinite(motion.turn));
    LOST_FUZZ_ASSERT(std::abs(motion.forward) <= kSpeed * I::kMaxInterval + I::kSlackDistance + 1e-9);
    LOST_FUZZ_ASSERT(std::abs(motion.turn) <= kTurn * I::kMaxInterval + I::kSlackTurn + 1e-9);
  } else {
    sensor_msgs::msg::dds_::LaserScan_ m;
    if (!lost::fuzz::deserialize<lost::ros2::LaserScanType>(data, size, m)) return 0;
    lost::drivers::LaserScan out;
    if (lost::ros2::adapt_scan(lost::ros2::raw_scan(m), out)) return 0;
    LOST_FUZZ_ASSERT(out.ranges.size() == static_cast<std::size_t>(lost::ros2::kBeams));
    for (const float r : out.ranges) LOST_FUZZ_ASSERT(std::isfinite(r) && r >= 0.0f && r <= lost::ros2::kRangeCap + 1e-3);
  }
  return 0;
}
