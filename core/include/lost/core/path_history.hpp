#pragma once
// The robot's own path as keyframes, so that a better estimate of its heading
// drift can be applied to the past as well as to the future (Agent: drift
// calibration). Its frame is exact where the robot started; a heading that
// gains w per second has turned each later stretch of the path by w (t - t0),
// so turning each stretch back and summing again gives the path, and the
// Places on it, as an odometry without that drift would have measured them.
#include <cstddef>
#include <deque>
#include <optional>

#include "lost/core/geometry.hpp"

namespace lost::core {

class PathHistory {
 public:
  // One keyframe every spacing_s at most; the oldest go beyond max_keyframes
  // (the path before them can no longer be corrected).
  PathHistory(double spacing_s, std::size_t max_keyframes);

  // At robot time t the odometry stood at `position`, having taken `applied`
  // rad of drift correction out of its heading since the start.
  void record(double t, const Vec2& position, double applied);

  // Re-sums the path as if `rate` (rad/s) had been taken out since t0: every
  // stretch turns by applied - rate (t - t0). `now` and `position` are the
  // robot's present; returns where the present position moves to. The
  // keyframes take their new positions and corrections.
  Vec2 recalibrate(double rate, double t0, double now, const Vec2& position);

  // How far the last recalibrate() moved the path at time t (the nearest
  // keyframe at or before t), or nothing if t is older than the history.
  std::optional<Vec2> shift_at(double t) const;

  std::size_t size() const { return keys_.size(); }

 private:
  struct Key {
    double t;
    Vec2 position;
    double applied;
    Vec2 shift{0.0, 0.0};   // moved by the last recalibrate()
  };
  double spacing_s_;
  std::size_t max_keyframes_;
  std::deque<Key> keys_;
  Vec2 now_shift_{0.0, 0.0};
  double now_t_ = -1e300;
};

}  // namespace lost::core
