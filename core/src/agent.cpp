#include "lost/core/agent.hpp"

#include <algorithm>
#include <cmath>

namespace lost::core {

namespace {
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
const std::string& start_event_of(const AgentConfig& c) {
  return c.start_event.empty() ? c.task.back() : c.start_event;
}
}  // namespace

std::optional<Error<ConfigError>> check_config(const AgentConfig& c) {
  auto bad = [](ConfigError e, std::string m) { return std::optional{Error<ConfigError>{e, std::move(m)}}; };
  if (c.name.empty()) return bad(ConfigError::empty_name, "name: must not be empty");
  if (c.task.empty()) return bad(ConfigError::empty_task, "task: must list at least one Event");
  const std::string& start = start_event_of(c);
  if (std::find(c.task.begin(), c.task.end(), start) == c.task.end())
    return bad(ConfigError::unknown_start_event, "start_event: '" + start + "' is not in the task");
  const auto& l = c.lost;
  if (!(l.crumb_period_s > 0.0)) return bad(ConfigError::bad_parameter, "crumb_period_s: must be > 0");
  if (!(l.decay_s > 0.0)) return bad(ConfigError::bad_parameter, "decay_s: must be > 0");
  if (!(l.read_radius_m > 0.0)) return bad(ConfigError::bad_parameter, "read_radius_m: must be > 0");
  if (!(c.controller.cruise_speed > 0.0)) return bad(ConfigError::bad_parameter, "cruise_speed: must be > 0");
  if (!(c.wheel_base_m > 0.0)) return bad(ConfigError::bad_parameter, "wheel_base_m: must be > 0");
  return std::nullopt;
}

Agent::Agent(const AgentConfig& config, double start_time)
    : config_(config),
      events_(events_of(config)),
      odometry_(config.wheel_base_m),
      trail_(config.lost.read_radius_m, config.lost.decay_s, config.lost.max_trail_crumbs),
      task_(cycle_of(config, events_), *events_.find(start_event_of(config)), start_time, 0.0),
      controller_(config.controller, config.seed),
      crumb_clock_(config.lost.crumb_period_s, config.lost.min_move_m, start_time, 0.0),
      start_time_(start_time),
      last_now_(start_time) {
  // III-E: "On start-up each robot is told it is at Home/A, so it creates a Place with name A at the origin."
  trail_.experience(task_.last_event(), odometry_.pose().position, start_time);
}

void Agent::receive(const TrailPacket& packet, double now) {
  if (packet.robot == config_.name) {
    ++counters_.echoes_ignored;   // own crumbs went straight into the Trail
    return;
  }
  ++counters_.trails_received;
  auto checked = check_packet(packet, events_, config_.lost.limits);
  if (!checked) {
    count_rejection(checked.error().code);
    return;
  }
  auto merged = merge_trail(trail_, checked.value(), config_.lost.policy, config_.lost.limits, now);
  if (!merged) {
    count_rejection(merged.error().code);
    return;
  }
  ++counters_.trails_merged;
}

std::optional<double> Agent::TrailMemory::last_visit(double bearing, double ahead) const {
  const Pose2& pose = agent_.odometry_.pose();
  const Vec2 at = pose.position + ahead * Vec2{std::cos(pose.theta + bearing), std::sin(pose.theta + bearing)};
  return agent_.trail_.newest_near(at, agent_.config_.lost.read_radius_m, agent_.events_.size());
}

void Agent::experience(EventId e, const Vec2& at, double now) {
  const LostParams& lp = config_.lost;
  std::vector<PlacePair> moved;   // this robot's Places: before -> after
  std::optional<double> previous_visit;
  for (const Place& p : trail_.places()) {
    moved.push_back(PlacePair{p.location, p.event == e ? at : p.location});
    if (p.event == e) previous_visit = p.stamp;
  }
  trail_.experience(e, at, now);
  if (moved.size() < 2 || !previous_visit) return;   // one anchor says nothing about rotation
  auto t = similarity_from_places(moved, lp.limits);
  if (!t) return;                 // an ill-conditioned or implausible change: keep the Trail as it is
  if (lp.reanchor) {
    trail_.transform_all(t.value());
    ++counters_.reanchors;
  }
  const double half_cycle = 0.5 * (now - *previous_visit);
  if (lp.calibrate_drift && half_cycle > 2.0 * lp.crumb_period_s) {
    // A heading that gains w per second lays each leg rotated by w t, so the
    // way back is measured turned by (w - estimate) x half_cycle from the way out.
    const double measured = drift_rate_ + t->rotation / half_cycle;
    if (std::abs(measured) <= deg_to_rad(lp.max_drift_deg_per_min) / 60.0) {
      drift_rate_ += lp.drift_gain * (measured - drift_rate_);
      ++counters_.drift_updates;
      if (lp.recalibrate_path) recalibrate_path(now);
    }
  }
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
  trail_.move_all([&](const Crumb& c) {
    if (c.own)
      if (auto shift = path_.shift_at(c.t_created)) return Vec2{c.location + *shift};
    return fit ? fit.value().apply(c.location) : c.location;
  });
  for (const Place& p : places) trail_.experience(p.event, p.location, p.stamp);
}

std::optional<Hint> Agent::read_trail(const Vec2& at, double now) {
  const ReadingParams& p = config_.reading;
  if (progress_ && ((at - progress_->at).norm() > p.forget_distance_m || now - progress_->time > p.forget_after_s))
    progress_.reset();
  if (now < search_until_) return std::nullopt;
  auto hint = trail_.best_crumb_near(task_.goal(), at, config_.lost.read_radius_m);
  const auto search = [&] {
    search_until_ = now + p.search_s;
    progress_.reset();
    chasing_.reset();
    return std::nullopt;
  };
  if (!hint || (progress_ && hint->d >= progress_->d)) {   // nothing (better) in reach: no information
    chasing_.reset();
    return std::nullopt;
  }
  if (hint->distance <= p.reach_radius_m) {
    progress_ = Progress{hint->d, at, now};
    if (hint->d < p.goal_d_s) return search();   // the trail says "here", yet no Event
  }
  if (!chasing_ || hint->d < chasing_->d) {
    chasing_ = Progress{hint->d, at, now};
    chase_roam_ = 0.0;
  }
  chase_roam_ = std::max(chase_roam_, (at - chasing_->at).norm());
  if (now - chasing_->time > p.stuck_after_s || (now - chasing_->time > p.still_after_s && chase_roam_ < p.still_radius_m)) {
    return search();   // the hints' d stopped falling: they lie where it cannot go
  }
  return hint;
}

StepOutput Agent::step(const StepInput& in) {
  StepOutput out;
  const double now = std::max(in.now, last_now_);
  const double dt = now - last_now_;
  last_now_ = now;

  odometry_.integrate(in.odometry);
  if (config_.lost.calibrate_drift) {
    odometry_.correct_heading(-drift_rate_ * dt);
    drift_applied_ += drift_rate_ * dt;
  }
  path_.record(now, odometry_.pose().position, drift_applied_);
  const Pose2& pose = odometry_.pose();

  for (const auto& name : in.events) {
    const auto id = events_.find(name);
    if (!id || *id != task_.goal()) {
      ++counters_.events_ignored;
      continue;
    }
    experience(*id, pose.position, now);   // II-C.1
    if (auto trip = task_.experience(*id, now, odometry_.odometer())) out.trips.push_back(*trip);
    progress_.reset();   // a new goal
    chasing_.reset();
    search_until_ = -1e300;
  }

  for (const TrailPacket* packet : in.received) receive(*packet, now);   // II-C.2
  counters_.crumbs_decayed += trail_.decay(now);                          // II-B

  last_hint_ = read_trail(pose.position, now);   // II-D
  ControlInput control;
  control.now = now;
  control.heading = pose.theta;
  control.speed = dt > 0.0 ? odometry_.last_speed() / dt : 0.0;
  control.scan = in.scan;
  control.memory = &memory_;
  if (last_hint_) {
    control.hint_heading = last_hint_->heading;
    control.hint_distance = last_hint_->distance;
  }
  out.command = controller_.step(control);

  if (crumb_clock_.due(now, odometry_.odometer())) {   // II-C: every S seconds while moving
    auto crumbs = crumbs_to_drop(task_, trail_, pose.position, now, config_.lost.crumb_per_event);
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
