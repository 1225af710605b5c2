#pragma once
// core::Agent: one robot's mind. Its host steps it at a fixed control rate
// (10 Hz of the robot's time):
//
//   Agent agent(config, start_time);          // experiences config.start_event at (0, 0), if any
//   loop:
//     StepOutput out = agent.step(input);     // odometry, Events, received trails, scan in
//     send out.command to the body; broadcast out.broadcast; record out.trips
//
// Inside one step, in this order: integrate odometry and hold its heading to
// the walls (WallCompass, compass.hpp); experience Events (a goal
// Event sets its Place and completes a trip); check and merge received trails;
// decay the Trail; read the Trail for the goal; run the controller; drop a
// crumb if one is due. The same code runs in lost-sim and in lost-agent.
//
// Re-anchoring (LostParams::reanchor): the robot's frame drifts, so its own
// older crumbs drift away from where it now believes things are. When an
// Event moves one of its Places, the Places before and after define a
// similarity, exactly as between two robots (II-A.5): the robot treats its
// past self as a team-mate and carries its Trail into the present frame. Its
// own crumbs since its last Event stay where they are: they were laid in the
// frame it stands in now, like its pose, not against the old Places. Carried
// along, those crumbs (its way back to where it came from) ended up a Place's
// shift from the robot (at drift 0, the spread of where an Event triggers, up
// to twice its radius), often out of reach just as it set off along them.
//
// Drift calibration (LostParams::calibrate_drift, until the compass has noted
// the building's direction: a fit on a path the compass has already
// corrected closes its loops at whatever rate it last had, and each change
// of the estimate turns the heading past the compass's window): the Agent keeps its path
// as keyframes (PathHistory, one per 4 s and one at every Event) and the
// times of its Events. Each later visit of a Place closes a loop, and the
// rate that best closes them all is the drift estimate (fit_loop_drift,
// drift.hpp). The Agent takes it out of
// its odometric heading every step and applies it to the past as well
// (LostParams::recalibrate_path): it sums its path again without the drift,
// moves its Places, its own crumbs and its pose there, and carries
// team-mates' crumbs through the old-to-new Place similarity. Its frame then
// stays the frame it started in, and what is left between robots is a
// constant difference of frames: exactly what the Place transform removes.
// A revisited Place is then the mean of its last place_mean_visits visits
// on the corrected path: each trigger falls somewhere in the Event's radius.
// Before any loop closes (LostParams::drift_from_team, optimistic policy:
// the robots started aligned), the first arrival at a second Place takes
// the rate that turns this robot's way there onto its team-mates' way
// between the same Places (fit_team_drift): a first trip can take long
// enough for the drift to turn a frame past use before any loop closes.
// Only team-mates that have closed a loop count (TeamMates): one on its own
// first trip has Places where its drift put them. A robot that reached its
// second Place before any team-mate had closed a loop takes the estimate
// when the first one does, if it has not been back to a Place itself by
// then: its way between the two is still the one its drift turned.
// Policy none (the earlier system) corrects nothing of its own frame.
//
// The explorer's goal (ControlInput::goal_heading, goal_source()): the
// robot's own Place for its goal; or, before it has one, with
// LostParams::explore_by_team_goal the team-mates' Place for it through a
// Place both know, and otherwise (explore_to_team_trail) the nearest crumb
// of the team's trail to it (goal_estimate()). Until it has been at its
// goal, a robot meets the trail only where its random search crosses it;
// heading for the trail's nearest crumb brings the robot within r of it,
// and the trail leads on. The figures behind these rules are in
// docs/experiments.md.
//
// Reading the trail (II-D, with memory of progress and rules for setting it
// aside): TrailReader, reading.hpp.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lost/core/compass.hpp"
#include "lost/core/controller.hpp"
#include "lost/core/drift.hpp"
#include "lost/core/events.hpp"
#include "lost/core/flat_index.hpp"
#include "lost/core/laying.hpp"
#include "lost/core/merge.hpp"
#include "lost/core/odometry.hpp"
#include "lost/core/params.hpp"
#include "lost/core/path_history.hpp"
#include "lost/core/reading.hpp"
#include "lost/core/task_cycle.hpp"
#include "lost/core/team_mates.hpp"
#include "lost/core/trail.hpp"

namespace lost::core {

struct AgentConfig {
  std::string name;
  std::vector<std::string> task;     // the cycle of goal Events, e.g. {"source", "home"}
  std::string start_event;           // experienced at start, at the origin; empty: the robot knows no
                                     // Event (switched on where it stands) and the first task Event
                                     // it meets starts its cycle (task_cycle.hpp)
  LostParams lost{};
  ControllerParams controller{};
  ReadingParams reading{};
  CompassParams compass{};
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
  std::uint64_t reanchors = 0;         // Trail carried into a moved frame
  std::uint64_t drift_updates = 0;     // drift-rate measurements taken
  RejectCounts rejected{};
};

// Where the explorer's goal came from at the last step (goal_estimate()).
enum class GoalSource { none, own_place, team_goal, team_trail };
const char* to_string(GoalSource s);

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
  // Where the robot believed its goal lay at the last step: its own Place, or
  // before it has one, the team's word for it (optimistic; agent.hpp top).
  const std::optional<Vec2>& goal_estimate() const { return goal_estimate_; }
  GoalSource goal_source() const { return goal_source_; }
  // Why the last step's hint was given or not (reading.hpp).
  ReadReason read_reason() const { return reader_.last_reason(); }
  // The robot a crumb's Crumb::sender names: this robot for 0, "" when unknown.
  std::string_view sender_name(std::uint16_t id) const;
  // The estimated systematic heading drift of this robot's odometry (rad/s).
  double drift_estimate() const { return compass_.direction() ? compass_.rate() : drift_rate_; }
  // The building's direction the compass holds the heading to (rad, this robot's frame), once noted.
  std::optional<double> compass_direction() const { return compass_.direction(); }
  void count_rejection(Reject r) { ++counters_.rejected[static_cast<std::size_t>(r)]; }

 private:
  void experience(EventId e, const Vec2& at, double now);
  void recalibrate_path(double now);
  void calibrate_from_team(EventId reached, double now);   // `reached`: this robot's second Place
  void calibrate_late(double now);
  bool fit_drift();
  // Loop closures and team-mates calibrate the drift until the compass holds the heading.
  bool calibrates_drift() const { return config_.lost.calibrate_drift && !compass_.direction(); }
  std::uint16_t sender_id(const std::string& name);
  static constexpr std::uint16_t kUnknownSender = Trail::kUnknownSender;
  double max_drift_rate() const { return deg_to_rad(config_.lost.max_drift_deg_per_min) / 60.0; }   // rad/s
  Vec2 mean_visit(EventId e) const;

  // The explorer's memory: the Trail's newest crumb ahead of the robot.
  class TrailMemory final : public VisitMemory {
   public:
    explicit TrailMemory(const Agent& agent) : agent_(agent) {}
    std::optional<double> last_visit(double bearing, double ahead) const override;
   private:
    const Agent& agent_;
  };

  AgentConfig config_;
  EventSet events_;
  Odometry odometry_;
  WallCompass compass_;
  Trail trail_;
  TaskCycle task_;
  Controller controller_;
  TrailReader reader_;
  CrumbClock crumb_clock_;
  AgentCounters counters_;
  std::optional<Hint> last_hint_;
  double drift_rate_ = 0.0;            // rad/s, taken out of the odometric heading
  double drift_applied_ = 0.0;         // rad taken out since the start
  bool loops_closed_ = false;          // drift_rate_ comes from this robot's own loop closures
  double start_time_;
  std::vector<Visit> visits_;          // this robot's Events that the path history still covers, oldest first
  TeamMates team_;                     // until the first drift estimate: each sender heard
  CheckedTrail heard_;                 // the trail being received: kept so its vectors keep their capacity
  std::optional<Vec2> team_goal_;      // team_.goal_through() or the trail's nearest crumb, as of team_goal_at_
  std::optional<Vec2> goal_estimate_;
  GoalSource goal_source_ = GoalSource::none;
  std::vector<std::string> senders_;   // Crumb::sender - 1 indexes it
  FlatIndex sender_index_;             // its inverse, by name_hash(): one lookup per trail received
  double team_goal_at_ = -1e300;
  PathHistory path_{4.0, 3600};        // 4 h of the path, a keyframe per crumb period
  TrailMemory memory_{*this};
  std::uint32_t seq_ = 0;
  double last_now_;
};

}  // namespace lost::core
