#include "lost/core/agent.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace lost::core {

namespace {
constexpr double kClosureBlurM = 2.0;    // m: how far apart two triggers of one Event's 1 m radius can be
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
}  // namespace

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
      trail_(config.lost.read_radius_m, config.lost.decay_s, config.lost.max_trail_crumbs),
      task_(cycle_of(config, events_), start_event_of(config, events_), start_time, 0.0),
      controller_(config.controller, config.seed),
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
  if (counters_.drift_updates == 0 && config_.lost.drift_from_team && config_.lost.calibrate_drift &&
      config_.lost.policy == MergePolicy::optimistic && hear_team_mate(packet.robot, checked.value()))
    calibrate_late(now);
  auto merged = merge_trail(trail_, checked.value(), config_.lost.policy, config_.lost.limits, now);
  if (!merged) {
    count_rejection(merged.error().code);
    return;
  }
  ++counters_.trails_merged;
}

bool Agent::hear_team_mate(const std::string& name, const CheckedTrail& trail) {
  // Each crumb says when its Event happened (t - d, the sender's clock). Two
  // different times for one Event mean the sender has been back to a Place:
  // it has closed a loop, so its drift is out of its frame (or it corrects
  // none, and its Places are no worse for it). Before that, its Places are
  // where its drifting odometry put them, and a team-mate that calibrated
  // against them would take that error for its own drift.
  constexpr std::size_t kMaxTeam = 256;   // a hostile network must not grow this without bound
  constexpr double kSameEventS = 1.0;     // one Event seen in crumbs dropped at different times
  auto it = team_.find(name);
  if (it == team_.end()) {
    if (team_.size() >= kMaxTeam) return false;
    it = team_.emplace(name, TeamMate{}).first;
  }
  TeamMate& mate = it->second;
  const bool knew = mate.knows_frame();
  mate.places = trail.places;
  for (const Crumb& c : trail.crumbs) {
    const double at = c.t_created - c.d;
    const auto [seen, first] = mate.event_at.emplace(c.event, at);
    if (!first && std::abs(seen->second - at) > kSameEventS) mate.looped = true;
  }
  return !knew && mate.knows_frame();
}

void Agent::calibrate_late(double now) {
  // A robot that reached its second Place before any team-mate had closed a
  // loop took no first estimate there; the first team-mate to close one gives
  // it its way between the two, as long as it has not been back to either.
  if (trail_.places().size() == 2 && task_.trips() == 1) calibrate_from_team(*task_.last_event(), now);
}

bool Agent::team_knows_frame() const {
  return std::any_of(team_.begin(), team_.end(), [](const auto& m) { return m.second.knows_frame(); });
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
  if (corrects_frame && lp.calibrate_drift && revisit && fit_drift() && lp.recalibrate_path) {
    recalibrate_path(now);
    here = mean_visit(e);   // the robot stands at odometry_.pose(), its Place is the mean of its visits
  }
  std::vector<PlacePair> moved;   // this robot's Places: before -> after
  for (const Place& p : trail_.places()) moved.push_back(PlacePair{p.location, p.event == e ? here : p.location});
  trail_.experience(e, here, now);
  if (!revisit && moved.size() == 1 && team_knows_frame()) calibrate_from_team(e, now);
  if (moved.size() < 2 || !revisit) return;   // one anchor says nothing about rotation
  auto t = similarity_from_places(moved, lp.limits);
  if (!t) return;                 // an ill-conditioned or implausible change: keep the Trail as it is
  if (corrects_frame && lp.reanchor) {
    trail_.transform_all(t.value());
    ++counters_.reanchors;
  }
}

std::optional<Vec2> Agent::team_goal() const {
  // Where team-mates that have been at the goal say it is, through a Place
  // both know (optimistic: the frames started aligned). Only the explorer's
  // bias uses it; it never becomes a Place (merge.hpp).
  Vec2 sum{0.0, 0.0};
  int n = 0;
  for (const auto& [name, mate] : team_) {
    if (!mate.knows_frame()) continue;
    const auto& places = mate.places;
    const auto goal = std::find_if(places.begin(), places.end(), [&](const Place& p) { return p.event == task_.goal(); });
    if (goal == places.end()) continue;
    for (const Place& p : places)
      if (const Place* mine = trail_.place(p.event); mine && p.event != task_.goal()) {
        sum += goal->location - p.location + mine->location;
        ++n;
        break;
      }
  }
  if (n == 0) return std::nullopt;
  return sum / n;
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
  // Loop closures: each later visit of an Event should land where its first
  // visit in the history did. A heading that gains w per second turns the
  // path between them by w (t - t0); the rate that, taken out of the whole
  // recorded path, best closes every loop is the estimate. The Event's
  // trigger radius blurs each closure by a metre or so, which matters less
  // the longer the loops: the estimate sharpens as the history grows.
  std::vector<double> times;
  std::vector<std::pair<std::size_t, std::size_t>> loops;
  for (std::size_t i = 0; i < visits_.size(); ++i) {
    times.push_back(visits_[i].t);
    for (std::size_t j = 0; j < i; ++j)
      if (visits_[j].event == visits_[i].event) {
        loops.emplace_back(j, i);
        break;
      }
  }
  double span = 0.0;
  for (const auto& [a, b] : loops) span = std::max(span, times[b] - times[a]);
  if (loops.empty() || span < 2.0 * config_.lost.crumb_period_s) return false;
  const auto misclosure = [&](double rate) {
    const std::vector<Vec2> at = path_.resummed_at(rate, start_time_, times);
    double sum = 0.0;
    for (const auto& [a, b] : loops) sum += (at[b] - at[a]).squaredNorm();
    return sum;
  };
  // A coarse scan (5 degrees over the longest loop per step) finds the right
  // basin, within a quarter turn of the last estimate once there is one; a
  // golden-section search then refines it.
  const double max_rate = max_drift_rate();
  const double step = deg_to_rad(5.0) / span;
  const double blur = static_cast<double>(loops.size()) * kClosureBlurM * kClosureBlurM;
  // A long winding loop can close at more than one rate. Of the rates that
  // close every loop within the Event's blur, take the one nearest the last
  // estimate (or, before any, nearest the team's estimate or none at all).
  const auto scan = [&](double center, double half) {
    std::vector<double> rates, costs;
    for (double r = std::max(-max_rate, center - half); r <= std::min(max_rate, center + half); r += step) {
      rates.push_back(r);
      costs.push_back(misclosure(r));
    }
    std::optional<double> nearest, lowest;
    double lowest_cost = 0.0;
    for (std::size_t i = 0; i < rates.size(); ++i) {
      if (!lowest || costs[i] < lowest_cost) {
        lowest = rates[i];
        lowest_cost = costs[i];
      }
      const bool local_min = (i == 0 || costs[i] <= costs[i - 1]) && (i + 1 == rates.size() || costs[i] <= costs[i + 1]);
      if (local_min && costs[i] <= blur && (!nearest || std::abs(rates[i] - drift_rate_) < std::abs(*nearest - drift_rate_)))
        nearest = rates[i];
    }
    return std::pair{nearest, lowest};
  };
  // A first estimate from team-mates (calibrate_from_team) does not narrow the
  // scan: theirs may be as far off as this robot's own frame. And when no rate
  // near the last estimate closes the loops, that estimate was a wrong basin
  // (a first loop of 99 minutes at 10 deg/min settled on 6.5): look everywhere.
  // If nothing anywhere closes them, the lowest misclosure near the estimate stands.
  auto [nearest, lowest] = loops_closed_ ? scan(drift_rate_, std::clamp(deg_to_rad(90.0) / span, 4.0 * step, max_rate))
                                         : scan(0.0, max_rate);
  if (!nearest && loops_closed_) nearest = scan(0.0, max_rate).first;
  if (!lowest) return false;
  const double best = nearest.value_or(*lowest);
  constexpr double kGolden = 0.6180339887498949;
  double lo = best - step, hi = best + step;
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double f1 = misclosure(x1), f2 = misclosure(x2);
  for (int i = 0; i < 30; ++i) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kGolden * (hi - lo);
      f1 = misclosure(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kGolden * (hi - lo);
      f2 = misclosure(x2);
    }
  }
  const double rate = 0.5 * (lo + hi);
  if (std::abs(rate) > max_rate) return false;   // implausible: keep the last estimate
  drift_rate_ = rate;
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
  Vec2 sum{0.0, 0.0};
  for (const auto& [name, mate] : team_) {
    if (!mate.knows_frame()) continue;
    const Place* from = nullptr;
    const Place* to = nullptr;
    for (const Place& p : mate.places) {
      if (p.event == other->event) from = &p;
      if (p.event == reached) to = &p;
    }
    if (from && to && (to->location - from->location).norm() >= config_.lost.limits.min_baseline_m)
      sum += (to->location - from->location).normalized();
  }
  team_.clear();
  if (sum.norm() < 1e-9 || (mine->location - other->location).norm() < config_.lost.limits.min_baseline_m) return;
  const double team_bearing = std::atan2(sum.y(), sum.x());
  const std::vector<double> ends{other->stamp, mine->stamp};   // both Places lie on keyframes
  const auto misalignment = [&](double rate) {
    const std::vector<Vec2> at = path_.resummed_at(rate, start_time_, ends);
    const Vec2 way = at[1] - at[0];
    return wrap_angle(std::atan2(way.y(), way.x()) - team_bearing);
  };
  // Secant steps: the misalignment is close to linear in the rate.
  const double max_rate = max_drift_rate();
  double r0 = 0.0, f0 = misalignment(r0);
  double r1 = deg_to_rad(1.0) / 60.0, f1 = misalignment(r1);
  for (int i = 0; i < 8 && std::abs(f1) > deg_to_rad(0.2) && f1 != f0; ++i) {
    const double r2 = std::clamp(r1 - f1 * (r1 - r0) / (f1 - f0), -max_rate, max_rate);
    r0 = r1;
    f0 = f1;
    r1 = r2;
    f1 = misalignment(r1);
  }
  if (std::abs(f1) > deg_to_rad(2.0)) return;   // no rate within reason explains the difference
  drift_rate_ = r1;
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
  const double held = now - chasing_->time;   // the hints' d stopped falling: they lie where it cannot go
  if (held > p.stuck_after_s) return search();
  if (held > p.still_after_s && chase_roam_ < p.still_radius_m) {
    // ... unless a team-mate close by holds it up: two robots meeting at a
    // junction dance for a while, and a search then sends one the wrong way.
    const auto mate = trail_.newest_near(at, p.meeting_radius_m, events_.size(), true);
    if (!mate || now - *mate > p.still_after_s) return search();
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
  goal_estimate_.reset();
  if (const Place* own = trail_.place(task_.goal())) {
    goal_estimate_ = own->location;
  } else if (config_.lost.explore_by_team_goal && team_knows_frame()) {
    if (now - team_goal_at_ >= config_.lost.crumb_period_s) {   // a team changes no faster than its crumbs
      team_goal_ = team_goal();
      team_goal_at_ = now;
    }
    goal_estimate_ = team_goal_;
  } else if (config_.lost.explore_to_team_trail) {
    if (now - team_goal_at_ >= config_.lost.crumb_period_s) {   // the Trail changes no faster than its crumbs
      team_goal_ = trail_.nearest_crumb(task_.goal(), pose.position);
      team_goal_at_ = now;
    }
    goal_estimate_ = team_goal_;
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
