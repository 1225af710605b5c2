#include "lost/core/agent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace lost::core {

namespace {
constexpr std::size_t kMaxVisits = 512;  // bounds the loop-closure fit's work

EventSet events_of(const AgentConfig& c) {
  EventSet set;
  for (const auto& e : c.task) set.intern(e);
  return set;
}
std::vector<EventId> cycle_of(const AgentConfig& c, const EventSet& events) {
  std::vector<EventId> cycle;
  for (const auto& e : c.task) cycle.push_back(*events.find(e));
  return cycle;
}
std::optional<EventId> start_event_of(const AgentConfig& c, const EventSet& events) {
  if (c.start_event.empty()) return std::nullopt;
  return events.find(c.start_event);
}
// FNV-1a: names are short, and a large team's robot hears thousands of trails a second.
std::uint64_t name_hash(std::string_view name) {
  std::uint64_t hash = 0xCBF29CE484222325ULL;
  for (const char ch : name) hash = (hash ^ static_cast<unsigned char>(ch)) * 0x100000001B3ULL;
  return hash;
}
}  // namespace

const char* to_string(GoalSource s) {
  switch (s) {
    case GoalSource::none: return "none";
    case GoalSource::own_place: return "own_place";
    case GoalSource::team_goal: return "team_goal";
    case GoalSource::team_trail: return "team_trail";
  }
  return "unknown";
}

std::optional<Error<ConfigError>> check_config(const AgentConfig& c) {
  auto bad = [](ConfigError e, std::string m) { return std::optional{Error<ConfigError>{e, std::move(m)}}; };
  if (c.name.empty()) return bad(ConfigError::empty_name, "name: must not be empty");
  if (c.task.empty()) return bad(ConfigError::empty_task, "task: must list at least one Event");
  if (!c.start_event.empty() && std::find(c.task.begin(), c.task.end(), c.start_event) == c.task.end())
    return bad(ConfigError::unknown_start_event, "start_event: '" + c.start_event + "' is not in the task");
  const auto& l = c.lost;
  if (!(l.crumb_period_s > 0.0)) return bad(ConfigError::bad_parameter, "crumb_period_s: must be > 0");
  if (!(l.decay_s > 0.0)) return bad(ConfigError::bad_parameter, "decay_s: must be > 0");
  if (!(l.read_radius_m > 0.0)) return bad(ConfigError::bad_parameter, "read_radius_m: must be > 0");
  if (!(c.controller.cruise_speed > 0.0)) return bad(ConfigError::bad_parameter, "cruise_speed: must be > 0");
  if (!(c.controller.full_speed_bearing >= 0.0 && c.controller.full_speed_bearing < c.controller.stop_bearing &&
        c.controller.stop_bearing <= std::numbers::pi))
    return bad(ConfigError::bad_parameter, "full_speed_bearing, stop_bearing: need 0 <= full < stop <= pi");
  if (!(c.wheel_base_m > 0.0)) return bad(ConfigError::bad_parameter, "wheel_base_m: must be > 0");
  return std::nullopt;
}

Agent::Agent(const AgentConfig& config, double start_time)
    : config_(config),
      events_(events_of(config)),
      odometry_(config.wheel_base_m),
      compass_(config.compass),
      trail_(config.lost.read_radius_m, config.lost.decay_s, config.lost.max_trail_crumbs),
      task_(cycle_of(config, events_), start_event_of(config, events_), start_time, 0.0),
      controller_(config.controller, config.seed),
      reader_(config.reading, config.lost.read_radius_m, events_.size()),
      crumb_clock_(config.lost.crumb_period_s, config.lost.min_move_m, start_time, 0.0),
      start_time_(start_time),
      last_now_(start_time) {
  // III-E: "On start-up each robot is told it is at Home/A, so it creates a Place with name A at the origin."
  // A robot switched on where it stands is told nothing and has no Place yet.
  path_.record(start_time, odometry_.pose().position, 0.0);   // the path, and its first loop, begin here
  if (const auto start = task_.last_event()) {
    trail_.experience(*start, odometry_.pose().position, start_time);
    visits_.push_back(Visit{*start, start_time});
  }
}

std::uint16_t Agent::sender_id(const std::string& name) {
  // Only traces read it; a hostile network must not grow the table without
  // bound, and the Trail keeps a crumb's sender in a byte.
  constexpr std::size_t kMaxSenders = Trail::kMaxStoredSender;
  const std::uint64_t hash = name_hash(name);
  const auto is_name = [&](std::uint32_t k) { return senders_[k] == name; };
  if (const std::uint32_t k = sender_index_.find(hash, is_name); k != FlatIndex::kNone)
    return static_cast<std::uint16_t>(k + 1);
  if (senders_.size() >= kMaxSenders) return kUnknownSender;
  sender_index_.insert(hash, static_cast<std::uint32_t>(senders_.size()));
  senders_.push_back(name);
  return static_cast<std::uint16_t>(senders_.size());
}

std::string_view Agent::sender_name(std::uint16_t id) const {
  if (id == 0) return config_.name;
  if (id == kUnknownSender || id > senders_.size()) return "";
  return senders_[id - 1];
}

void Agent::receive(const TrailPacket& packet, double now) {
  if (packet.robot == config_.name) {
    ++counters_.echoes_ignored;   // own crumbs went straight into the Trail
    return;
  }
  ++counters_.trails_received;
  if (const auto error = check_packet_into(packet, events_, config_.lost.limits, heard_)) {
    count_rejection(error->code);
    return;
  }
  const std::uint16_t sender = sender_id(packet.robot);
  for (Crumb& c : heard_.crumbs) c.sender = sender;
  if (counters_.drift_updates == 0 && config_.lost.drift_from_team && calibrates_drift() &&
      config_.lost.policy == MergePolicy::optimistic && team_.hear(packet.robot, heard_))
    calibrate_late(now);
  auto merged = merge_trail(trail_, heard_, config_.lost.policy, config_.lost.limits, now);
  if (!merged) {
    count_rejection(merged.error().code);
    return;
  }
  ++counters_.trails_merged;
}

void Agent::calibrate_late(double now) {
  // A robot that reached its second Place before any team-mate had closed a
  // loop took no first estimate there; the first team-mate to close one gives
  // it its way between the two, as long as it has not been back to either.
  if (trail_.places().size() == 2 && task_.trips() == 1) calibrate_from_team(*task_.last_event(), now);
}

std::optional<double> Agent::TrailMemory::last_visit(double bearing, double ahead) const {
  const Pose2& pose = agent_.odometry_.pose();
  const Vec2 at = pose.position + ahead * Vec2{std::cos(pose.theta + bearing), std::sin(pose.theta + bearing)};
  return agent_.trail_.newest_near(at, agent_.config_.lost.read_radius_m, agent_.events_.size());
}

void Agent::experience(EventId e, const Vec2& at, double now) {
  const LostParams& lp = config_.lost;
  const bool revisit = trail_.place(e) != nullptr;
  visits_.push_back(Visit{e, now});
  while (visits_.size() > 1 && (visits_.front().t < path_.oldest() || visits_.size() > kMaxVisits))
    visits_.erase(visits_.begin());
  const bool corrects_frame = lp.policy != MergePolicy::none;   // see MergePolicy::none
  Vec2 here = at;
  if (corrects_frame && calibrates_drift() && revisit && fit_drift() && lp.recalibrate_path) {
    recalibrate_path(now);
    here = mean_visit(e);   // the robot stands at odometry_.pose(), its Place is the mean of its visits
  }
  std::vector<PlacePair> moved;   // this robot's Places: before -> after
  double leg_start = -std::numeric_limits<double>::infinity();   // this robot's last Event before this one
  for (const Place& p : trail_.places()) {
    moved.push_back(PlacePair{p.location, p.event == e ? here : p.location});
    leg_start = std::max(leg_start, p.stamp);
  }
  trail_.experience(e, here, now);
  if (!revisit && moved.size() == 1 && team_.any_knows_frame()) calibrate_from_team(e, now);
  if (moved.size() < 2 || !revisit) return;   // one anchor says nothing about rotation
  auto t = similarity_from_places(moved, lp.limits);
  if (!t) return;                 // an ill-conditioned or implausible change: keep the Trail as it is
  if (corrects_frame && lp.reanchor) {
    // The robot's own crumbs since its last Event lie in the frame it stands
    // in now, as its pose does: only what was laid against the old Places moves.
    const Similarity2::Linear map = t.value().linear();
    trail_.move_all([&](const Crumb& c) { return c.own && c.t_created >= leg_start ? c.location : map(c.location); });
    ++counters_.reanchors;
  }
}

Vec2 Agent::mean_visit(EventId e) const {
  // Calibrated, the robot's visits of one Place all measure the same spot;
  // each trigger lies somewhere on the Event's radius, so their mean is the
  // better Place (one visit is the paper's rule: the last one wins).
  std::vector<double> times;
  for (const Visit& v : visits_)
    if (v.event == e) times.push_back(v.t);
  const std::size_t n = std::min(times.size(), std::max<std::size_t>(config_.lost.place_mean_visits, 1));
  times.erase(times.begin(), times.end() - static_cast<std::ptrdiff_t>(n));
  Vec2 sum{0.0, 0.0};
  for (const Vec2& p : path_.resummed_at(drift_rate_, start_time_, times)) sum += p;
  return sum / static_cast<double>(n);
}

bool Agent::fit_drift() {
  const LoopFit fit{max_drift_rate(), 2.0 * config_.lost.crumb_period_s, drift_rate_, loops_closed_};
  const auto rate = fit_loop_drift(path_, start_time_, visits_, fit);
  if (!rate) return false;
  drift_rate_ = *rate;
  loops_closed_ = true;
  ++counters_.drift_updates;
  return true;
}

void Agent::calibrate_from_team(EventId reached, double now) {
  // Team-mates that know both Places say which way the second lies from the
  // first in the frame all robots started in; this robot's own way there is
  // turned by the drift it gathered on the way. Find the rate that, taken out
  // of its recorded path, turns its way onto theirs.
  const Place* mine = trail_.place(reached);
  const Place* other = nullptr;
  for (const Place& p : trail_.places())
    if (p.event != reached) other = &p;
  const auto team_bearing = team_.bearing(other->event, reached, config_.lost.limits.min_baseline_m);
  team_.clear();
  if (!team_bearing || (mine->location - other->location).norm() < config_.lost.limits.min_baseline_m) return;
  // Both Places lie on keyframes.
  const auto rate = fit_team_drift(path_, start_time_, other->stamp, mine->stamp, *team_bearing, max_drift_rate());
  if (!rate) return;
  drift_rate_ = *rate;
  ++counters_.drift_updates;
  if (config_.lost.recalibrate_path) recalibrate_path(now);
}

void Agent::recalibrate_path(double now) {
  const Pose2 pose = odometry_.pose();
  const double target = drift_rate_ * (now - start_time_);
  const Vec2 moved_to = path_.recalibrate(drift_rate_, start_time_, now, pose.position);
  odometry_.set_pose(Pose2{moved_to, wrap_angle(pose.theta + drift_applied_ - target)});
  drift_applied_ = target;
  // The Places and this robot's own crumbs move with the path; team-mates'
  // crumbs follow the Places through the old-to-new similarity, as in re-anchoring.
  std::vector<PlacePair> moved;
  std::vector<Place> places(trail_.places().begin(), trail_.places().end());
  for (Place& p : places) {
    const Vec2 to = p.location + path_.shift_at(p.stamp).value_or(Vec2{0.0, 0.0});
    moved.push_back(PlacePair{p.location, to});
    p.location = to;
  }
  const auto fit = similarity_from_places(moved, config_.lost.limits);   // 2+ Places: a drift update needs them
  std::optional<Similarity2::Linear> map;
  if (fit) map = fit.value().linear();
  trail_.move_all([&](const Crumb& c) {
    if (c.own)
      if (auto shift = path_.shift_at(c.t_created)) return Vec2{c.location + *shift};
    return map ? (*map)(c.location) : c.location;
  });
  for (const Place& p : places) trail_.experience(p.event, p.location, p.stamp);
}

StepOutput Agent::step(const StepInput& in) {
  StepOutput out;
  const double now = std::max(in.now, last_now_);
  const double dt = now - last_now_;
  last_now_ = now;

  odometry_.integrate(in.odometry);
  if (calibrates_drift()) {
    odometry_.correct_heading(-drift_rate_ * dt);
    drift_applied_ += drift_rate_ * dt;
  }
  const double turn_rate = dt > 0.0 ? (in.odometry.right - in.odometry.left) / config_.wheel_base_m / dt : 0.0;
  odometry_.correct_heading(compass_.step(in.scan, odometry_.pose().theta, turn_rate, now, dt));
  path_.record(now, odometry_.pose().position, drift_applied_, !in.events.empty());
  const Pose2& pose = odometry_.pose();

  for (const auto& name : in.events) {
    const auto id = events_.find(name);
    if (!id || !task_.accepts(*id)) {
      ++counters_.events_ignored;
      continue;
    }
    experience(*id, pose.position, now);   // II-C.1
    if (auto trip = task_.experience(*id, now, odometry_.odometer())) out.trips.push_back(*trip);
    reader_.new_goal();
  }

  for (const TrailPacket* packet : in.received) receive(*packet, now);   // II-C.2
  counters_.crumbs_decayed += trail_.decay(now);                          // II-B

  const LineOfSight sight(in.scan, pose, config_.reading.sight_tolerance_m);
  last_hint_ = reader_.read(trail_, task_.goal(), pose.position, now, &sight);   // II-D
  ControlInput control;
  control.now = now;
  control.heading = pose.theta;
  control.speed = dt > 0.0 ? odometry_.last_speed() / dt : 0.0;
  control.scan = in.scan;
  control.memory = &memory_;
  goal_estimate_.reset();
  goal_source_ = GoalSource::none;
  if (const Place* own = trail_.place(task_.goal())) {
    goal_estimate_ = own->location;
    goal_source_ = GoalSource::own_place;
  } else if (config_.lost.explore_by_team_goal && team_.any_knows_frame()) {
    if (now - team_goal_at_ >= config_.lost.crumb_period_s) {   // a team changes no faster than its crumbs
      team_goal_ = team_.goal_through(task_.goal(), trail_);   // only the explorer's bias: never a Place
      team_goal_at_ = now;
    }
    goal_estimate_ = team_goal_;
    if (goal_estimate_) goal_source_ = GoalSource::team_goal;
  } else if (config_.lost.explore_to_team_trail) {
    if (now - team_goal_at_ >= config_.lost.crumb_period_s) {   // the Trail changes no faster than its crumbs
      team_goal_ = trail_.nearest_crumb(task_.goal(), pose.position);
      team_goal_at_ = now;
    }
    goal_estimate_ = team_goal_;
    if (goal_estimate_) goal_source_ = GoalSource::team_trail;
  }
  if (goal_estimate_ && (*goal_estimate_ - pose.position).norm() > 1e-6) {
    const Vec2 to_goal = *goal_estimate_ - pose.position;
    control.goal_heading = std::atan2(to_goal.y(), to_goal.x());
  }
  if (last_hint_) {
    control.hint_heading = last_hint_->heading;
    control.hint_distance = last_hint_->distance;
  }
  out.command = controller_.step(control);

  if (crumb_clock_.due(now, odometry_.odometer())) {   // II-C: every S seconds while moving
    auto crumbs = crumbs_to_drop(task_, trail_, pose.position, now, config_.lost.crumb_per_event);
    if (crumbs.empty()) return out;   // no Event yet: nothing to say
    out.broadcast = temporary_trail(config_.name, seq_++, now, trail_, crumbs, events_);
    for (Crumb c : crumbs) {
      c.own = true;
      trail_.add_crumb(c);   // already in this frame
    }
    ++counters_.trails_sent;
  }
  return out;
}

}  // namespace lost::core
