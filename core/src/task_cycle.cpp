#include "lost/core/task_cycle.hpp"

#include <algorithm>

namespace lost::core {

TaskCycle::TaskCycle(std::vector<EventId> cycle, EventId start_event, double start_time, double start_odometer)
    : cycle_(std::move(cycle)), last_event_(start_event), last_time_(start_time), last_odometer_(start_odometer) {
  // The last occurrence: in [source1, home, source2, home] starting at home,
  // the robot has just finished the cycle and seeks source1.
  const auto it = std::find(cycle_.rbegin(), cycle_.rend(), start_event);
  const auto start_index = cycle_.size() - 1 - static_cast<std::size_t>(it - cycle_.rbegin());
  goal_index_ = (start_index + 1) % cycle_.size();
  const EventId max_id = *std::max_element(cycle_.begin(), cycle_.end());
  times_.resize(std::max<std::size_t>(max_id, start_event) + 1);
  times_[start_event] = start_time;
}

std::optional<double> TaskCycle::last_time_of(EventId e) const {
  return e < times_.size() ? times_[e] : std::nullopt;
}

std::optional<TripRecord> TaskCycle::experience(EventId e, double now, double odometer) {
  if (e != goal()) return std::nullopt;
  TripRecord trip{trips_, last_event_, e, last_time_, now, odometer - last_odometer_};
  ++trips_;
  last_event_ = e;
  last_time_ = now;
  last_odometer_ = odometer;
  times_[e] = now;
  goal_index_ = (goal_index_ + 1) % cycle_.size();
  return trip;
}

}  // namespace lost::core
