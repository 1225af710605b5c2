#pragma once
// Successive poses of a base's own odometry (nav_msgs/Odometry) turned into
// the motion the core integrates in its own frame: forward distance and turn
// since the last take(). Pure: stamps are parameters.
//
// A base's odometry can reset (a restarted driver starts again at 0), carry
// NaN, or arrive out of order. None of these may become a wild increment:
//   - a pose that is not finite is dropped;
//   - a stamp at or before the previous one is dropped (out of order, or a
//     repeat); one well before it (a restarted simulation) rebases instead;
//   - motion faster than the base can move, over the time between stamps,
//     is a jump: the pose becomes the new reference and contributes nothing.
// Each case is counted; the caller logs.
#include <cstdint>
#include <optional>

#include "lost/core/geometry.hpp"

namespace lost::ros2 {

struct Motion {
  double forward = 0.0;   // m, along the body's heading (negative: backwards)
  double turn = 0.0;      // rad, counter-clockwise
};

enum class OdomVerdict { first, accepted, not_finite, repeated, backwards, jump };

struct OdomCounters {
  std::uint64_t accepted = 0, not_finite = 0, repeated = 0, backwards = 0, jumps = 0;
};

class OdometryIncrements {
 public:
  // The base's limits bound how far it can move in one interval between stamps.
  OdometryIncrements(double max_speed_m_s, double max_turn_rad_s) : max_speed_(max_speed_m_s), max_turn_(max_turn_rad_s) {}

  OdomVerdict add(double stamp_s, const core::Pose2& pose);
  // The motion since the previous take(), and zero after it.
  Motion take();
  const OdomCounters& counters() const { return counters_; }

  // A rate limit is only as good as the stamps: intervals longer than this
  // count as this long, so a reset during a gap still shows as a jump.
  static constexpr double kMaxInterval = 1.0;     // s
  static constexpr double kSlackDistance = 0.05;  // m: jitter of a pose estimate
  static constexpr double kSlackTurn = 0.1;       // rad
  static constexpr double kRestart = 1.0;         // s: a stamp this far back is a restart, not reordering

 private:
  double max_speed_, max_turn_;
  std::optional<double> last_stamp_;
  core::Pose2 last_pose_{};
  Motion pending_{};
  OdomCounters counters_{};
};

}  // namespace lost::ros2
