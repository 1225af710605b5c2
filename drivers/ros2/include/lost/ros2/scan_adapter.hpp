#pragma once
// Any laser's scan (sensor_msgs/LaserScan: any field of view, beam count,
// start angle and direction) resampled onto the one layout the controller
// is built and tested on: 361 beams, half a degree apart, from -90 to +90
// degrees of the body's heading. The controller then behaves the same
// behind a Hokuyo (270 degrees, 720 beams), a TurtleBot 3's LDS (360
// degrees, 360 beams, starting straight ahead) or a SICK (180, 361).
//
// Ranges, as REP 117 defines them:
//   +inf, or at or beyond range_max   nothing hit: no return
//   -inf                              too close to measure: an obstacle at range_min
//   NaN, or below range_min (LDS: 0)  no measurement: ignored
// Each output beam takes the nearest obstacle among the input beams whose
// span covers it (a coarser laser's beam covers several output beams). An
// output beam no input beam covers (a laser narrower than 180 degrees) is
// unknown, shown as no return, and counted.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "lost/drivers/driver.hpp"

namespace lost::ros2 {

struct RawScan {
  double angle_min = 0.0;
  double angle_increment = 0.0;   // may be negative: a laser mounted upside down
  double range_min = 0.0;
  double range_max = 0.0;
  std::span<const float> ranges;
};

struct ScanAdaptation {
  std::size_t ignored = 0;   // input beams with no measurement
  std::size_t unseen = 0;    // output beams no input beam covers
};

// Output layout; kRangeCap keeps what the controller sees within the range
// it was tuned on (the simulator's laser reaches 8 m).
inline constexpr int kBeams = 361;
inline constexpr double kRangeCap = 8.0;
inline constexpr std::size_t kMaxInputBeams = 100000;

// Resamples `in` into `out`, or names why the scan is unusable (its header
// fields; nothing of `out` is kept then).
std::optional<std::string> adapt_scan(const RawScan& in, drivers::LaserScan& out, ScanAdaptation* stats = nullptr);

}  // namespace lost::ros2
