#pragma once
// The task: a cycle of goal Events, e.g. [source, home] or
// [source1, home, source2, home]. Experiencing the goal completes a trip and
// makes the next Event of the cycle the goal. A robot switched on where it
// stands knows no Event yet: the first Event of the cycle it meets starts the
// cycle (no trip: it began nowhere), and until then it seeks the cycle's first.
#include <cstdint>
#include <optional>
#include <vector>

#include "lost/core/events.hpp"

namespace lost::core {

struct TripRecord {
  std::uint32_t index = 0;   // 0, 1, 2 ... for this robot
  EventId from = 0;
  EventId to = 0;
  double start = 0.0;        // robot time of the Event that began the trip
  double end = 0.0;
  double distance = 0.0;     // odometric distance travelled during the trip (m)
};

class TaskCycle {
 public:
  // `start_event` has just been experienced at `start_time`, with the odometer
  // at `start_odometer`; the goal is the Event after its last place in the cycle.
  // No start_event: the robot knows none, and started at start_time.
  // Precondition (checked at the edge): the cycle is non-empty and holds start_event.
  TaskCycle(std::vector<EventId> cycle, std::optional<EventId> start_event, double start_time, double start_odometer);

  EventId goal() const { return cycle_[goal_index_]; }
  const std::vector<EventId>& cycle() const { return cycle_; }
  // Whether experiencing `e` moves the cycle on: the goal, or before any
  // Event, any Event of the cycle.
  bool accepts(EventId e) const;
  std::optional<EventId> last_event() const { return last_event_; }
  double last_event_time() const { return last_time_; }   // the start time until there is one
  // When `e` was last experienced, if ever (the start Event counts).
  std::optional<double> last_time_of(EventId e) const;
  std::uint32_t trips() const { return trips_; }

  // An Event it does not accept changes nothing and returns nothing; nor does
  // the first Event of a robot that started knowing none, which only starts the cycle.
  std::optional<TripRecord> experience(EventId e, double now, double odometer);

 private:
  void start_at(EventId e, double now);

  std::vector<EventId> cycle_;
  std::size_t goal_index_ = 0;
  std::optional<EventId> last_event_;
  double last_time_;
  double last_odometer_;
  std::uint32_t trips_ = 0;
  std::vector<std::optional<double>> times_;   // by EventId
};

}  // namespace lost::core
