#pragma once
// core::Agent: one robot's mind. Its host steps it at a fixed control rate
// (10 Hz of the robot's time):
//
//   Agent agent(config, start_time);          // experiences config.start_event at (0, 0)
//   loop:
//     StepOutput out = agent.step(input);     // odometry, Events, received trails, scan in
//     send out.command to the body; broadcast out.broadcast; record out.trips
//
// Inside one step, in this order: integrate odometry; experience Events (a goal
// Event sets its Place and completes a trip); check and merge received trails;
// decay the Trail; read the Trail for the goal; run the controller; drop a
// crumb if one is due. The same code runs in lost-sim and in lost-agent.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lost/core/controller.hpp"
#include "lost/core/events.hpp"
#include "lost/core/laying.hpp"
#include "lost/core/merge.hpp"
#include "lost/core/odometry.hpp"
#include "lost/core/params.hpp"
#include "lost/core/task_cycle.hpp"
#include "lost/core/trail.hpp"

namespace lost::core {

struct AgentConfig {
  std::string name;
  std::vector<std::string> task;     // the cycle of goal Events, e.g. {"source", "home"}
  std::string start_event;           // experienced at start; empty means the task's last
  LostParams lost{};
  ControllerParams controller{};
  double wheel_base_m = 0.33;        // Pioneer 2DX
  std::uint32_t seed = 1;            // the controller's random choices
};

enum class ConfigError { empty_name, empty_task, unknown_start_event, bad_parameter };
// Checks an AgentConfig once, at the edge, before an Agent is built from it.
std::optional<Error<ConfigError>> check_config(const AgentConfig& config);

struct StepInput {
  double now = 0.0;                               // robot time (s), non-decreasing
  WheelIncrement odometry{};                      // since the previous step
  ScanView scan{};
  std::span<const std::string> events{};          // Events the body experienced since the previous step
  std::span<const TrailPacket* const> received{}; // trails from the network since the previous step
};

struct StepOutput {
  VelocityCommand command{};
  std::optional<TrailPacket> broadcast;           // the temporary trail, when a crumb is dropped
  std::vector<TripRecord> trips;
};

struct AgentCounters {
  std::uint64_t trails_sent = 0;
  std::uint64_t trails_received = 0;   // other robots' trails seen (echoes excluded)
  std::uint64_t trails_merged = 0;
  std::uint64_t echoes_ignored = 0;
  std::uint64_t events_ignored = 0;    // unknown or not the goal
  std::uint64_t crumbs_decayed = 0;
  RejectCounts rejected{};
};

class Agent {
 public:
  // Precondition: check_config(config) found nothing.
  Agent(const AgentConfig& config, double start_time);

  StepOutput step(const StepInput& in);

  // Hands over one received trail outside step() (a host may do this as samples arrive).
  void receive(const TrailPacket& packet, double now);

  const std::string& name() const { return config_.name; }
  const EventSet& events() const { return events_; }
  const Trail& trail() const { return trail_; }
  const TaskCycle& task() const { return task_; }
  const Pose2& pose() const { return odometry_.pose(); }
  double odometer() const { return odometry_.odometer(); }
  ControlState state() const { return controller_.state(); }
  const AgentCounters& counters() const { return counters_; }
  const std::optional<Hint>& last_hint() const { return last_hint_; }
  void count_rejection(Reject r) { ++counters_.rejected[static_cast<std::size_t>(r)]; }

 private:
  AgentConfig config_;
  EventSet events_;
  Odometry odometry_;
  Trail trail_;
  TaskCycle task_;
  Controller controller_;
  CrumbClock crumb_clock_;
  AgentCounters counters_;
  std::optional<Hint> last_hint_;
  std::uint32_t seq_ = 0;
  double last_now_;
};

}  // namespace lost::core
