#include "lost/core/path_history.hpp"

#include <algorithm>

#include "lost/core/transform.hpp"

namespace lost::core {

namespace {
Vec2 rotated(const Vec2& v, double angle) { return Similarity2{1.0, angle, {0.0, 0.0}}.apply(v); }
}  // namespace

PathHistory::PathHistory(double spacing_s, std::size_t max_keyframes)
    : spacing_s_(spacing_s), max_keyframes_(std::max<std::size_t>(max_keyframes, 2)) {}

void PathHistory::record(double t, const Vec2& position, double applied, bool force) {
  if (!keys_.empty() && (t <= keys_.back().t || (!force && t - keys_.back().t < spacing_s_))) return;
  keys_.push_back(Key{t, position, applied});
  while (keys_.size() > max_keyframes_) keys_.pop_front();
}

template <class F>
Vec2 PathHistory::resum(double rate, double t0, const Vec2& position, F&& at_key) const {
  const auto turn = [&](const Key& k) { return k.applied - rate * (k.t - t0); };
  // The oldest keyframe stays put: it is the start, or the oldest point left to correct from.
  Vec2 summed = keys_.front().position;
  double previous_turn = turn(keys_.front());
  at_key(std::size_t{0}, summed);
  for (std::size_t k = 1; k < keys_.size(); ++k) {
    // A stretch turns by the mean of its ends' turns: the drift grows along it.
    const double key_turn = turn(keys_[k]);
    summed += rotated(keys_[k].position - keys_[k - 1].position, 0.5 * (previous_turn + key_turn));
    previous_turn = key_turn;
    at_key(k, summed);
  }
  return summed + rotated(position - keys_.back().position, previous_turn);
}

Vec2 PathHistory::recalibrate(double rate, double t0, double now, const Vec2& position) {
  if (keys_.empty()) return position;
  std::vector<Vec2> moved(keys_.size());
  const Vec2 summed = resum(rate, t0, position, [&](std::size_t k, const Vec2& at) { moved[k] = at; });
  for (std::size_t k = 0; k < keys_.size(); ++k) {
    keys_[k].shift = moved[k] - keys_[k].position;
    keys_[k].position = moved[k];
    keys_[k].applied = rate * (keys_[k].t - t0);
  }
  now_shift_ = summed - position;
  now_t_ = now;
  return summed;
}

std::vector<Vec2> PathHistory::resummed_at(double rate, double t0, std::span<const double> times) const {
  std::vector<Vec2> out(times.size(), Vec2{0.0, 0.0});
  if (keys_.empty()) return out;
  // Each time takes the keyframe at or before it (the oldest, if it is older).
  std::vector<std::size_t> key_of(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    auto it = std::upper_bound(keys_.begin(), keys_.end(), times[i], [](double v, const Key& k) { return v < k.t; });
    key_of[i] = it == keys_.begin() ? 0 : static_cast<std::size_t>(std::prev(it) - keys_.begin());
  }
  std::vector<Vec2> at(keys_.size());
  resum(rate, t0, keys_.back().position, [&](std::size_t k, const Vec2& p) { at[k] = p; });
  for (std::size_t i = 0; i < times.size(); ++i) out[i] = at[key_of[i]];
  return out;
}

std::optional<Vec2> PathHistory::shift_at(double t) const {
  if (t >= now_t_) return now_shift_;
  if (keys_.empty() || t < keys_.front().t) return std::nullopt;
  auto it = std::upper_bound(keys_.begin(), keys_.end(), t, [](double v, const Key& k) { return v < k.t; });
  return std::prev(it)->shift;
}

}  // namespace lost::core
