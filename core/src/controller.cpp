#include "lost/core/controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lost::core {

namespace {
constexpr double kCandidateStep = deg_to_rad(5.0);
constexpr double kCandidateMax = deg_to_rad(80.0);   // beyond this the 180-degree laser cannot vouch for a path
// Turning round from dead ends: at the first few the explorer chooses its way
// round afresh (2 to 10 pass the unit worlds), then it keeps it for a few
// more (three of 0.9 of a half turn: right round), then squeezes out.
constexpr int kFreshTurnsRound = 3;
constexpr int kTurnsRoundBeforeSqueeze = 3;
constexpr double kSqueezeS = 15.0;   // s the squeeze out holds before a dead end counts again
// Which of a scan's summaries a beam counts in, fixed by its bearing (Controller::sectors_).
enum BeamSector : std::uint8_t { kLeftHalf = 1, kFront = 2, kLeftSide = 4, kRightSide = 8, kOpeningPoint = 16 };
}  // namespace

std::string_view to_string(ControlState s) {
  switch (s) {
    case ControlState::explore: return "explore";
    case ControlState::follow: return "follow";
    case ControlState::turn: return "turn";
    case ControlState::panic: return "panic";
  }
  return "unknown";
}

namespace {
std::vector<double> candidate_bearings() {
  std::vector<double> out;
  for (double b = -kCandidateMax; b <= kCandidateMax + 1e-9; b += kCandidateStep) out.push_back(b);
  return out;
}
}  // namespace

Controller::Controller(ControllerParams params, std::uint32_t seed)
    : p_(params), rng_(seed), candidate_(candidate_bearings()), fan_(candidate_, kCandidateStep) {
  free_.resize(candidate_.size());
  is_open_.assign(candidate_.size(), false);
  was_open_.assign(candidate_.size(), false);
}

void Controller::analyse(const ScanView& scan, double exact_within) {
  const std::size_t n = scan.ranges.size();
  if (cos_.size() != n || cached_min_ != scan.angle_min || cached_inc_ != scan.angle_increment) {
    cos_.resize(n);
    sin_.resize(n);
    steps_.resize(n);
    sectors_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      cos_[i] = std::cos(a);
      sin_[i] = std::sin(a);
      steps_[i] = fan_.steps_from_first(a);
      // Openings need no finer than a degree: every other beam of a SICK's half-degree scan.
      const bool opening_point = i % 2 == 0 || scan.angle_increment >= deg_to_rad(0.75);
      sectors_[i] = static_cast<std::uint8_t>((a > 0 ? kLeftHalf : 0) | (std::abs(a) < deg_to_rad(60.0) ? kFront : 0) |
                                              (a > deg_to_rad(25.0) ? kLeftSide : 0) |
                                              (a < -deg_to_rad(25.0) ? kRightSide : 0) |
                                              (opening_point ? kOpeningPoint : 0));
    }
    cached_min_ = scan.angle_min;
    cached_inc_ = scan.angle_increment;
  }
  range_.resize(n);
  points_.make_room(n);
  // Locals, not members, while the beams are read: a member would be stored
  // and loaded again every beam, since the points' stores might alias it.
  // Whether a beam returned selects values rather than branches: it is data,
  // which a branch predictor cannot learn.
  constexpr double kNone = 1e9;
  double front_min = kNone, left_min = kNone, right_min = kNone, left_space = 0.0, right_space = 0.0;
  double* const px = points_.x.data();
  double* const py = points_.y.data();
  double* const ps = points_.steps.data();
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i];
    const unsigned sector = sectors_[i];
    const bool finite = std::isfinite(r);
    const double seen = finite ? std::min(r, scan.range_max) : scan.range_max;
    if (sector & kLeftHalf) left_space += seen; else right_space += seen;
    const bool hit = (r < scan.range_max) & (r > 0.0);   // false for NaN and both infinities
    range_[i] = hit ? r : scan.range_max;
    // Which sectors a beam is in follows the beam's index, which the branches
    // below learn; whether it hit does not.
    const double returned = hit ? r : kNone;
    if (sector & kFront) front_min = std::min(front_min, returned);
    if (sector & kLeftSide) left_min = std::min(left_min, returned);
    if (sector & kRightSide) right_min = std::min(right_min, returned);
    px[count] = r * cos_[i];
    py[count] = r * sin_[i];
    ps[count] = steps_[i];
    count += static_cast<std::size_t>(hit & ((sector & kOpeningPoint) != 0));
  }
  points_.size = count;
  front_min_ = front_min;
  left_min_ = left_min;
  right_min_ = right_min;
  left_space_ = left_space;
  right_space_ = right_space;
  // Free distance along each candidate (free_space.hpp): exact below
  // exact_within, and beyond it says only so.
  fan_.free_distances(points_, p_.body_radius + p_.path_margin, exact_within, scan.range_max, free_);
  // A direction opens at open_distance and closes only below it less a
  // margin, so openings do not flicker at the threshold.
  openings_.clear();
  for (std::size_t k = 0; k < candidate_.size(); ++k) {
    const bool open = free_[k] >= p_.open_distance - (was_open_[k] ? p_.open_hysteresis : 0.0);
    const bool continues = k > 0 && is_open_[k - 1];
    is_open_[k] = open;
    if (!open) continue;
    if (continues)
      openings_.back().hi = candidate_[k];
    else
      openings_.push_back(Opening{candidate_[k], candidate_[k]});
  }
  was_open_ = is_open_;
  find_bodies(scan);
}

void Controller::find_bodies(const ScanView& scan) {
  // A run of returns with no jump between neighbours, no wider than a robot,
  // standing in front of what lies either side of it: a robot, not a wall.
  bodies_.clear();
  if (p_.pass_clearance <= 0.0) return;
  const std::size_t n = scan.ranges.size();
  const double near = p_.pass_look_ahead + 1.0;   // range_: filled by analyse()
  const auto point = [&](std::size_t i) { return Vec2{range_[i] * cos_[i], range_[i] * sin_[i]}; };
  constexpr double kJoin2 = 0.15 * 0.15, kStandOut = 0.3;
  const double max_width2 = std::pow(2.8 * p_.body_radius, 2);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    // Cut by the scan's edge, a run may be the near end of a wall: runs start after beam 0.
    // Both tests first, then one branch that is seldom taken and so predicted.
    const bool near_enough = range_[i] <= near;
    const bool stands_out = range_[i - 1] > range_[i] + kStandOut;
    if (!(near_enough & stands_out)) continue;
    const Vec2 first = point(i);
    Vec2 last = first;
    std::size_t j = i;
    while (j + 1 < n && range_[j + 1] < scan.range_max) {
      const Vec2 next = point(j + 1);
      if ((next - last).squaredNorm() >= kJoin2 || (next - first).squaredNorm() >= max_width2) break;
      last = next;
      ++j;
    }
    if (j > i && j + 1 < n && range_[j + 1] > range_[j] + kStandOut && (point(j + 1) - last).squaredNorm() >= kJoin2) {
      Vec2 centre{0.0, 0.0};
      for (std::size_t k = i; k <= j; ++k) centre += point(k) + p_.body_radius * Vec2{cos_[k], sin_[k]};
      bodies_.push_back(centre / static_cast<double>(j - i + 1));
    }
    i = j;
  }
}

double Controller::pass_bodies(double bearing) const {
  // Keep a robot ahead on the left: both of two that meet head on step right.
  // One already well to the right is passed on its left instead.
  if (bodies_.empty()) return wrap_angle(bearing);   // nearly always: no trigonometry per step
  double shift = 0.0;
  double nearest = p_.pass_look_ahead;
  const double c = std::cos(bearing), s = std::sin(bearing);
  for (const Vec2& b : bodies_) {
    const double along = b.x() * c + b.y() * s;
    const double lat = -b.x() * s + b.y() * c;   // + left of the way
    if (along <= 0.0 || along >= nearest || std::abs(lat) >= p_.pass_clearance) continue;
    const double aim = lat > -0.3 * p_.pass_clearance ? lat - p_.pass_clearance : lat + p_.pass_clearance;
    shift = std::atan2(aim, along);
    nearest = along;
  }
  return wrap_angle(bearing + std::clamp(shift, -deg_to_rad(50.0), deg_to_rad(50.0)));
}

double Controller::free_along(double bearing) const {
  const double f = (std::clamp(bearing, -kCandidateMax, kCandidateMax) + kCandidateMax) / kCandidateStep;
  const auto k = std::min(static_cast<std::size_t>(std::lround(f)), free_.size() - 1);
  return free_[k];
}

double Controller::range_along(double bearing) const {
  // As LineOfSight's beam_toward (sight.cpp), from the ranges analyse() kept.
  const double beam = std::round((bearing - cached_min_) / cached_inc_);
  if (!(cached_inc_ > 0.0) || !(beam >= 0.0) || beam >= static_cast<double>(range_.size()))
    return std::numeric_limits<double>::infinity();   // not seen: nothing known to stand in the way
  return range_[static_cast<std::size_t>(beam)];
}

double Controller::Opening::gap(double bearing) const {
  return bearing < lo ? lo - bearing : (bearing > hi ? bearing - hi : 0.0);
}

std::optional<std::size_t> Controller::nearest_opening(double bearing) const {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < openings_.size(); ++i)
    if (!best || openings_[i].gap(bearing) < openings_[*best].gap(bearing)) best = i;
  return best;
}

double Controller::steer_within(const Opening& o, double bearing) const {
  // Keep off the edges of the opening: they graze an obstacle.
  const double margin = std::min(deg_to_rad(10.0), 0.5 * (o.hi - o.lo));
  return std::clamp(bearing, o.lo + margin, o.hi - margin);
}

std::optional<double> Controller::detour(double bearing) const {
  // The free direction nearest the wanted one; on a near-tie the right-hand
  // one, so that two robots that meet head on both step to their right.
  std::optional<double> best;
  double best_cost = 0.0;
  for (std::size_t k = 0; k < candidate_.size(); ++k) {
    if (free_[k] < p_.detour_free) continue;
    const double cost = std::abs(candidate_[k] - bearing) + (candidate_[k] > bearing ? deg_to_rad(10.0) : 0.0);
    if (!best || cost < best_cost) {
      best = candidate_[k];
      best_cost = cost;
    }
  }
  return best;
}

VelocityCommand Controller::turn_toward(double bearing) {
  if (turn_dir_ == 0.0) turn_dir_ = bearing >= 0.0 ? 1.0 : -1.0;   // commit: no dithering at 180 degrees
  return {0.0, turn_dir_ * p_.max_turn_rate};
}

VelocityCommand Controller::drive_toward(double wanted) {
  turn_dir_ = 0.0;
  const double bearing = pass_bodies(wanted);
  double omega = 1.8 * bearing;
  // Side walls push the robot off; corridors are followed at a distance.
  if (left_min_ < p_.wall_keep) omega -= 2.0 * (p_.wall_keep - left_min_);
  if (right_min_ < p_.wall_keep) omega += 2.0 * (p_.wall_keep - right_min_);
  omega = std::clamp(omega, -p_.max_turn_rate, p_.max_turn_rate);

  const double free_ahead = std::min(free_along(bearing), free_along(0.0) + 0.5);
  double v = p_.cruise_speed * std::clamp((free_ahead - 0.25) / 0.75, 0.0, 1.0);
  v *= std::clamp(1.0 - (std::abs(bearing) - p_.full_speed_bearing) / (p_.stop_bearing - p_.full_speed_bearing), 0.0, 1.0);
  return {v, omega};
}

VelocityCommand Controller::panic(const ControlInput& in) {
  state_ = ControlState::panic;
  const bool clear = front_min_ > p_.body_radius + p_.clear_gap && free_along(0.0) > 0.8;
  if (in.now >= panic_min_until_ && (clear || in.now >= panic_until_)) {
    panic_until_ = -1e9;
    stuck_since_ = -1.0;
    return {0.0, 0.0};
  }
  return {0.0, panic_dir_ * p_.max_turn_rate};
}

void Controller::wind(const ControlInput& in) {
  // Only turns made while driving count: a robot that turns round on the
  // spot (a dead end, a team-mate in the way) is not going round a room.
  constexpr double kDriving = 0.05;   // m/s
  if (last_wound_) {
    const double turned = in.speed > kDriving ? wrap_angle(in.heading - last_wound_->heading) : 0.0;
    winding_ = winding_ * std::exp(-(in.now - last_wound_->time) / p_.circling_window_s) + turned;
  }
  last_wound_ = Wound{in.heading, in.now};
}

std::size_t Controller::choose_opening(const ControlInput& in, bool circling) {
  if (in.goal_heading && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p_.explore_toward_goal) {
    const auto o = nearest_opening(wrap_angle(*in.goal_heading - in.heading));
    if (o) return *o;
  }
  constexpr double never = -1e18;
  std::vector<double> visited(openings_.size(), never);
  if (in.memory && p_.explore_by_memory)
    for (std::size_t i = 0; i < openings_.size(); ++i) {
      // Going round a room, the point beyond its far wall lies outside it:
      // never visited, so chosen lap after lap over the way out. Asked
      // about the wall's near side, the room is seen to be visited.
      const double middle = 0.5 * (openings_[i].lo + openings_[i].hi);
      const double ahead = circling ? std::min(p_.explore_look_ahead, range_along(middle)) : p_.explore_look_ahead;
      visited[i] = in.memory->last_visit(middle, ahead).value_or(never);
    }
  const double oldest = *std::min_element(visited.begin(), visited.end());
  std::vector<std::size_t> equals;
  for (std::size_t i = 0; i < openings_.size(); ++i)
    if (visited[i] <= oldest + p_.explore_same_visit_s) equals.push_back(i);
  std::uniform_int_distribution<std::size_t> pick(0, equals.size() - 1);
  return equals[pick(rng_)];
}

VelocityCommand Controller::step(const ControlInput& in) {
  // Every test of a free distance compares it with one of these, or with at
  // most 1 m more (full speed at 1 m, the hint's 0.3 m): beyond, only "farther" matters.
  analyse(in.scan, std::max({p_.open_distance, p_.detour_free, p_.dead_end_distance, in.hint_distance}) + 1.0);

  // Panic: entry on a close obstacle in front, or on no progress while driving.
  const bool too_close = front_min_ < p_.body_radius + p_.panic_gap;
  const bool stuck = stuck_since_ >= 0.0 && in.now - stuck_since_ > p_.stuck_time_s;
  if (panic_until_ < 0.0 && (too_close || stuck)) {
    panic_dir_ = left_space_ >= right_space_ ? 1.0 : -1.0;
    panic_min_until_ = in.now + 1.0;
    panic_until_ = in.now + 6.0;
    stuck_since_ = -1.0;
  }
  if (panic_until_ >= 0.0) {
    const VelocityCommand cmd = panic(in);
    if (panic_until_ >= 0.0) return cmd;
  }

  VelocityCommand cmd;
  const bool use_hint = in.hint_heading && in.hint_distance >= p_.hint_min_distance && in.now >= ignore_hint_until_;
  if (use_hint) {
    state_ = ControlState::follow;
    winding_ = 0.0;   // a trail leads: whatever the explorer went round is left
    last_wound_.reset();
    round_.active = false;
    const double bearing = wrap_angle(*in.hint_heading - in.heading - std::atan2(p_.keep_right, in.hint_distance));
    if (std::abs(bearing) > p_.behind_angle) turning_ = true;
    if (turning_ && std::abs(bearing) < p_.turn_done_angle) turning_ = false;
    if (turning_) {
      state_ = ControlState::turn;
      cmd = turn_toward(bearing);
    } else if (const auto way = openings_.empty() ? detour(bearing) : std::nullopt;
               way && free_along(bearing) < in.hint_distance + 0.3 &&
               (detour_since_ < 0.0 || in.now - detour_since_ <= p_.detour_max_s)) {
      // No opening, but room beside what is in the way (a robot coming the other way): go round it.
      if (detour_since_ < 0.0) detour_since_ = in.now;
      explore_heading_ = wrap_angle(in.heading + *way);
      cmd = drive_toward(*way);
    } else if (std::abs(bearing) < p_.turn_done_angle && free_along(bearing) + 0.3 < in.hint_distance &&
               !nearest_opening(bearing).has_value()) {
      // Facing the crumb, and something solid lies between: set the hint
      // aside and go on the way the robot was driving before it turned.
      ignore_hint_until_ = in.now + p_.blocked_hint_s;
      detour_since_ = -1.0;
      cmd = turn_toward(wrap_angle(explore_heading_ - in.heading));
    } else {
      // Exploring resumes along the way actually driven, never a turn's heading.
      const auto o = nearest_opening(bearing);
      if (o) detour_since_ = -1.0;
      const double steer = o ? steer_within(openings_[*o], bearing) : bearing;
      explore_heading_ = wrap_angle(in.heading + steer);
      cmd = drive_toward(steer);
    }
  } else {
    state_ = ControlState::explore;
    turning_ = false;
    wind(in);
    double bearing = wrap_angle(explore_heading_ - in.heading);
    if (round_.active && free_along(0.0) > round_.best_free) {
      round_.best_free = free_along(0.0);
      round_.best_heading = in.heading;
    }
    if (openings_.empty() && free_along(0.0) < p_.dead_end_distance && std::abs(bearing) <= p_.behind_angle &&
        in.now >= round_.squeeze_until) {
      // A dead end, reached: turn round toward the side with more room. A
      // robot may meet another on the way round (a door frame's edge, a
      // corridor's side wall) and choose again, but only a few times: then
      // it keeps turning the same way until it sees a way out. Choosing
      // afresh at each wall, a robot in a wide corridor's end turned from
      // one side wall to the other for hours. Turned right round with no
      // way out (it came in through a gap narrower than an opening's
      // corridor), it squeezes out the freest way it saw.
      round_.fires = round_.active ? round_.fires + 1 : 1;
      if (!round_.active) round_.best_free = -1.0;
      if (round_.fires <= kFreshTurnsRound) round_.dir = left_space_ >= right_space_ ? 1.0 : -1.0;
      if (round_.fires > kFreshTurnsRound + kTurnsRoundBeforeSqueeze) {
        explore_heading_ = round_.best_heading;
        round_ = RoundTurn{};
        round_.squeeze_until = in.now + kSqueezeS;
      } else {
        explore_heading_ = in.heading + round_.dir * 0.9 * std::numbers::pi;
        round_.active = true;
      }
      bearing = wrap_angle(explore_heading_ - in.heading);
    } else if (round_.active && std::abs(bearing) <= p_.turn_done_angle) {
      round_.active = false;
    }
    if (std::abs(bearing) > p_.behind_angle) {
      state_ = ControlState::turn;
      cmd = turn_toward(bearing);
    } else {
      // III-D explores at random at intersections. Optionally the choice uses
      // the Trail as a memory of where the team has been: the opening whose
      // region was visited least recently (never, best), at random among equals.
      // Going round a room, a door seen while driving past it is a choice at once.
      const bool circling = p_.circling_turns > 0.0 && std::abs(winding_) > 2.0 * std::numbers::pi * p_.circling_turns &&
                            in.speed >= 0.5 * p_.cruise_speed;
      const bool new_choice = openings_.size() > last_opening_count_ && openings_.size() >= 2 &&
                              (circling || in.now - last_choice_time_ > p_.explore_commit_s);
      if (new_choice) {
        const std::size_t k = choose_opening(in, circling);
        bearing = 0.5 * (openings_[k].lo + openings_[k].hi);
        explore_heading_ = wrap_angle(in.heading + bearing);
        last_choice_time_ = in.now;
      }
      if (auto o = nearest_opening(bearing)) {
        const double steer = steer_within(openings_[*o], bearing);
        // A choice holds for a while, but only while its opening is there;
        // otherwise the explorer's way bends with the corridor.
        const bool committed = in.now - last_choice_time_ <= p_.explore_commit_s &&
                               openings_[*o].gap(bearing) < deg_to_rad(20.0);
        if (!committed) explore_heading_ = wrap_angle(in.heading + steer);
        cmd = drive_toward(steer);
      } else {
        cmd = drive_toward(bearing);
      }
    }
    last_opening_count_ = openings_.size();
  }

  // No progress while asked to move forward starts the stuck timer.
  if (cmd.v > 0.05 && in.speed < 0.02) {
    if (stuck_since_ < 0.0) stuck_since_ = in.now;
  } else {
    stuck_since_ = -1.0;
  }
  return cmd;
}

}  // namespace lost::core
