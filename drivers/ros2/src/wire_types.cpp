#include "lost/ros2/wire_types.hpp"

namespace lost::ros2 {

namespace {
using wire::CdrWalk;

void header(CdrWalk& w) {
  w.u32();      // stamp.sec (int32)
  w.u32();      // stamp.nanosec
  w.string();   // frame_id
}
}  // namespace

bool odometry_within_bounds(const std::uint8_t* data, std::size_t size) {
  CdrWalk w(data, size);
  header(w);
  w.string();           // child_frame_id
  w.f64(3 + 4 + 36);    // pose: position, orientation, covariance
  w.f64(3 + 3 + 36);    // twist: linear, angular, covariance
  return w.ok();
}

bool laser_scan_within_bounds(const std::uint8_t* data, std::size_t size) {
  CdrWalk w(data, size);
  header(w);
  w.f32(7);   // angle_min, angle_max, angle_increment, time_increment, scan_time, range_min, range_max
  w.primitive_sequence(4, static_cast<std::uint32_t>(kMaxInputBeams));   // ranges
  w.primitive_sequence(4, static_cast<std::uint32_t>(kMaxInputBeams));   // intensities
  return w.ok();
}

bool string_within_bounds(const std::uint8_t* data, std::size_t size) {
  CdrWalk w(data, size);
  w.string();
  return w.ok();
}

bool clock_within_bounds(const std::uint8_t* data, std::size_t size) {
  CdrWalk w(data, size);
  w.u32();
  w.u32();
  return w.ok();
}

}  // namespace lost::ros2
