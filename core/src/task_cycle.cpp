#include "lost/core/task_cycle.hpp"

#include <algorithm>

namespace lost::core {

TaskCycle::TaskCycle(std::vector<EventId> cycle, std::optional<EventId> start_event, double start_time,
                     double start_odometer)
    : cycle_(std::move(cycle)), last_time_(start_time), last_odometer_(start_odometer) {
  times_.resize(static_cast<std::size_t>(*std::max_element(cycle_.begin(), cycle_.end())) + 1);
  if (start_event) start_at(*start_event, start_time);
}

void TaskCycle::start_at(EventId e, double now) {
  // The last occurrence: in [source1, home, source2, home] starting at home,
  // the robot has just finished the cycle and seeks source1.
  const auto it = std::find(cycle_.rbegin(), cycle_.rend(), e);
  const auto index = cycle_.size() - 1 - static_cast<std::size_t>(it - cycle_.rbegin());
  goal_index_ = (index + 1) % cycle_.size();
  last_event_ = e;
  last_time_ = now;
  times_[e] = now;
}

bool TaskCycle::accepts(EventId e) const {
  if (last_event_) return e == goal();
  return std::find(cycle_.begin(), cycle_.end(), e) != cycle_.end();
}

std::optional<double> TaskCycle::last_time_of(EventId e) const {
  return e < times_.size() ? times_[e] : std::nullopt;
}

std::optional<TripRecord> TaskCycle::experience(EventId e, double now, double odometer) {
  if (!accepts(e)) return std::nullopt;
  if (!last_event_) {
    start_at(e, now);
    last_odometer_ = odometer;
    return std::nullopt;
  }
  TripRecord trip{trips_, *last_event_, e, last_time_, now, odometer - last_odometer_};
  ++trips_;
  last_event_ = e;
  last_time_ = now;
  last_odometer_ = odometer;
  times_[e] = now;
  goal_index_ = (goal_index_ + 1) % cycle_.size();
  return trip;
}

}  // namespace lost::core
