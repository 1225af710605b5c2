#pragma once
// II-C: the temporary trail T_temp = {P in T_i} u {[E, L, d, t]}, dropped every
// S seconds while the robot moves.
#include <cstdint>
#include <string>
#include <vector>

#include "lost/core/events.hpp"
#include "lost/core/merge.hpp"
#include "lost/core/task_cycle.hpp"
#include "lost/core/trail.hpp"

namespace lost::core {

// Decides when to drop a crumb: every `period_s` of robot time, and only if the
// robot has travelled at least `min_move_m` since the last one.
class CrumbClock {
 public:
  CrumbClock(double period_s, double min_move_m, double start_time, double start_odometer)
      : period_(period_s), min_move_(min_move_m), last_time_(start_time), last_odometer_(start_odometer) {}

  bool due(double now, double odometer);   // true: drop one now (and the clock restarts)

 private:
  double period_;
  double min_move_;
  double last_time_;
  double last_odometer_;
};

// The crumbs to drop at `at`, now: one for the last Event, or (crumb_per_event)
// one for every Event the robot has experienced, d = time since that Event.
std::vector<Crumb> crumbs_to_drop(const TaskCycle& task, const Trail& trail, const Vec2& at, double now,
                                  bool crumb_per_event);

// The temporary trail: copies of every Place in `trail` plus `crumbs`, by name.
TrailPacket temporary_trail(const std::string& robot, std::uint32_t seq, double now, const Trail& trail,
                            const std::vector<Crumb>& crumbs, const EventSet& events);

}  // namespace lost::core
