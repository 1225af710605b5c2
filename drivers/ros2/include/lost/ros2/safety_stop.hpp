#pragma once
// When a base must be held still because what it senses is old: odometry or
// scans that last arrived more than stale_after_s ago. A controller steering
// on a frozen scan drives into what it cannot see. Pure: arrival times and
// the time now are parameters (the driver passes the host's steady clock).
#include <string>

namespace lost::ros2 {

class SafetyStop {
 public:
  explicit SafetyStop(double stale_after_s) : stale_after_(stale_after_s) {}

  void odometry_arrived(double t) { odom_ = t; }
  void scan_arrived(double t) { scan_ = t; }
  bool has_odometry() const { return odom_ > kNever; }
  bool has_scan() const { return scan_ > kNever; }

  // Why the base must stop at `now` ("no odometry for over 0.5 s"), or "" when it may move.
  std::string reason(double now) const;

 private:
  static constexpr double kNever = -1e300;
  double stale_after_;
  double odom_ = kNever, scan_ = kNever;
};

}  // namespace lost::ros2
