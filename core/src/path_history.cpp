#include "lost/core/path_history.hpp"

#include <algorithm>

#include "lost/core/transform.hpp"

namespace lost::core {

namespace {
Vec2 rotated(const Vec2& v, double angle) { return Similarity2{1.0, angle, {0.0, 0.0}}.apply(v); }
}  // namespace

PathHistory::PathHistory(double spacing_s, std::size_t max_keyframes)
    : spacing_s_(spacing_s), max_keyframes_(std::max<std::size_t>(max_keyframes, 2)) {}

void PathHistory::record(double t, const Vec2& position, double applied) {
  if (!keys_.empty() && t - keys_.back().t < spacing_s_) return;
  keys_.push_back(Key{t, position, applied});
  while (keys_.size() > max_keyframes_) keys_.pop_front();
}

Vec2 PathHistory::recalibrate(double rate, double t0, double now, const Vec2& position) {
  if (keys_.empty()) return position;
  const auto turn = [&](double t, double already) { return already - rate * (t - t0); };
  // The oldest keyframe stays put: it is the start, or the oldest point left to correct from.
  Vec2 summed = keys_.front().position;
  Vec2 previous = keys_.front().position;
  double previous_turn = turn(keys_.front().t, keys_.front().applied);
  keys_.front().shift = Vec2{0.0, 0.0};
  keys_.front().applied = rate * (keys_.front().t - t0);
  for (std::size_t k = 1; k < keys_.size(); ++k) {
    Key& key = keys_[k];
    summed += rotated(key.position - previous, previous_turn);
    previous = key.position;
    previous_turn = turn(key.t, key.applied);
    key.shift = summed - key.position;
    key.position = summed;
    key.applied = rate * (key.t - t0);
  }
  summed += rotated(position - previous, previous_turn);
  now_shift_ = summed - position;
  now_t_ = now;
  return summed;
}

std::optional<Vec2> PathHistory::shift_at(double t) const {
  if (t >= now_t_) return now_shift_;
  if (keys_.empty() || t < keys_.front().t) return std::nullopt;
  auto it = std::upper_bound(keys_.begin(), keys_.end(), t, [](double v, const Key& k) { return v < k.t; });
  return std::prev(it)->shift;
}

}  // namespace lost::core
