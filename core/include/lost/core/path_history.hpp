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
#include <span>
#include <vector>

#include "lost/core/geometry.hpp"

namespace lost::core {

class PathHistory {
 public:
  // One keyframe every spacing_s at most; the oldest go beyond max_keyframes
  // (the path before them can no longer be corrected).
  PathHistory(double spacing_s, std::size_t max_keyframes);

  // At robot time t the odometry stood at `position`, having taken `applied`
  // rad of drift correction out of its heading since the start. `force` keeps
  // it even within spacing_s of the last keyframe (an Event: Places then lie
  // on keyframes, and the stretch from the last keyframe to them is empty).
  void record(double t, const Vec2& position, double applied, bool force = false);

  // Re-sums the path as if `rate` (rad/s) had been taken out since t0: every
  // stretch between keyframes turns by applied - rate (t - t0), taken as the
  // mean of its two ends (the drift grows along it). `now` and `position` are the
  // robot's present; returns where the present position moves to. The
  // keyframes take their new positions and corrections.
  Vec2 recalibrate(double rate, double t0, double now, const Vec2& position);

  // Where the path stood at each of `times` (the keyframe at or before each)
  // if `rate` had been taken out since t0. Nothing changes.
  std::vector<Vec2> resummed_at(double rate, double t0, std::span<const double> times) const;
  // The oldest time the history still holds (the path before it cannot be corrected).
  double oldest() const { return keys_.empty() ? 0.0 : keys_.front().t; }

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
  // Sums the path again with `rate` taken out; calls at_key(k, where keyframe
  // k lands) for each and returns where `position` (the present) lands.
  template <class F>
  Vec2 resum(double rate, double t0, const Vec2& position, F&& at_key) const;

  double spacing_s_;
  std::size_t max_keyframes_;
  std::deque<Key> keys_;
  Vec2 now_shift_{0.0, 0.0};
  double now_t_ = -1e300;
};

}  // namespace lost::core
