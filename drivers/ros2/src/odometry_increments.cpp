#include "lost/ros2/odometry_increments.hpp"

#include <algorithm>
#include <cmath>

namespace lost::ros2 {

OdomVerdict OdometryIncrements::add(double stamp_s, const core::Pose2& pose) {
  if (!std::isfinite(stamp_s) || !std::isfinite(pose.position.x()) || !std::isfinite(pose.position.y()) ||
      !std::isfinite(pose.theta)) {
    ++counters_.not_finite;
    return OdomVerdict::not_finite;
  }
  if (!last_stamp_) {
    last_stamp_ = stamp_s;
    last_pose_ = pose;
    return OdomVerdict::first;
  }
  if (stamp_s <= *last_stamp_) {
    if (stamp_s < *last_stamp_ - kRestart) {   // the base or its simulation restarted: start again from here
      ++counters_.backwards;
      last_stamp_ = stamp_s;
      last_pose_ = pose;
      return OdomVerdict::backwards;
    }
    ++counters_.repeated;
    return OdomVerdict::repeated;
  }
  const double dt = std::min(stamp_s - *last_stamp_, kMaxInterval);
  const core::Vec2 d = pose.position - last_pose_.position;
  const double turn = core::wrap_angle(pose.theta - last_pose_.theta);
  last_stamp_ = stamp_s;
  const core::Pose2 before = last_pose_;
  last_pose_ = pose;
  if (d.norm() > max_speed_ * dt + kSlackDistance || std::abs(turn) > max_turn_ * dt + kSlackTurn) {
    ++counters_.jumps;
    return OdomVerdict::jump;
  }
  // The chord's component along the mean heading: a differential drive moves
  // along its heading, so the sideways part is noise of the estimate.
  const double mean = before.theta + 0.5 * turn;
  pending_.forward += d.x() * std::cos(mean) + d.y() * std::sin(mean);
  pending_.turn += turn;
  ++counters_.accepted;
  return OdomVerdict::accepted;
}

Motion OdometryIncrements::take() {
  const Motion m = pending_;
  pending_ = {};
  return m;
}

}  // namespace lost::ros2
