#pragma once
// Dead reckoning of a differential-drive base. The frame starts where the
// robot starts and drifts as its wheels and heading err: this is the robot's
// whole localization space.
#include "lost/core/geometry.hpp"

namespace lost::core {

// Distance each wheel rolled since the previous increment (m, forward positive).
struct WheelIncrement {
  double left = 0.0;
  double right = 0.0;
};

class Odometry {
 public:
  explicit Odometry(double wheel_base_m, Pose2 start = {}) : wheel_base_(wheel_base_m), pose_(start) {}

  void integrate(const WheelIncrement& inc);
  // Adds `dtheta` to the heading: a correction for a known systematic drift.
  void correct_heading(double dtheta) { pose_.theta = wrap_angle(pose_.theta + dtheta); }
  // Moves the estimate: the path behind it was summed again with a better drift.
  void set_pose(const Pose2& pose) { pose_ = pose; }

  const Pose2& pose() const { return pose_; }
  double odometer() const { return odometer_; }   // total |distance| travelled (m)
  double last_speed() const { return last_ds_; }   // distance of the last increment (m)

 private:
  double wheel_base_;
  Pose2 pose_;
  double odometer_ = 0.0;
  double last_ds_ = 0.0;
};

// The increment a perfect encoder pair reports for a body that moved `ds`
// forward and turned `dtheta`.
WheelIncrement wheel_increment_for(double ds, double dtheta, double wheel_base_m);

}  // namespace lost::core
