#include "lost/core/reading.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lost::core {

const char* to_string(ReadReason r) {
  switch (r) {
    case ReadReason::hint: return "hint";
    case ReadReason::ahead: return "ahead";
    case ReadReason::home_in: return "home_in";
    case ReadReason::nothing_in_reach: return "nothing_in_reach";
    case ReadReason::no_better: return "no_better";
    case ReadReason::circling: return "circling";
    case ReadReason::searching: return "searching";
    case ReadReason::goal_not_here: return "goal_not_here";
    case ReadReason::stuck: return "stuck";
    case ReadReason::still: return "still";
  }
  return "unknown";
}

void TrailReader::new_goal() {
  homing_failed_ = false;
  circle_.reset();
  progress_.reset();
  chasing_.reset();
  search_until_ = -1e300;
}

namespace {
// A hint toward a point that is not a crumb (a Place, a point of a circle): d 0, from this robot.
Hint hint_toward(const Vec2& target, const Vec2& at) {
  const Vec2 to = target - at;
  return Hint{0.0, target, std::atan2(to.y(), to.x()), to.norm(), 0};
}

// The circles the reader looks round, for the search and for open floor: eight points.
constexpr int kCirclePoints = 8;
Vec2 circle_point(const Vec2& centre, double radius, double start_angle, int i) {
  const double a = start_angle + 2.0 * std::numbers::pi * i / kCirclePoints;
  return centre + radius * Vec2{std::cos(a), std::sin(a)};
}
}  // namespace

std::optional<Hint> TrailReader::search(double now, ReadReason why, std::optional<Vec2> where,
                                        const LineOfSight* sight) {
  search_until_ = now + params_.search_s;
  progress_.reset();
  chasing_.reset();
  if (where && params_.circle_radius_m > 0.0 && open_floor_round(*where, sight)) circle_ = Circle{*where, 0.0, -1, now};
  return none(why);
}

bool TrailReader::open_floor_round(const Vec2& centre, const LineOfSight* sight) const {
  if (params_.open_floor_m <= 0.0 || !sight) return true;   // not asked, or nothing to judge by
  constexpr int kMinJudged = 3;
  int judged = 0;
  int open = 0;
  for (int i = 0; i < kCirclePoints; ++i) {
    const auto seen = sight->sees_past(circle_point(centre, params_.open_floor_m, 0.0, i), params_.sight_tolerance_m);
    if (!seen) continue;
    ++judged;
    open += *seen ? 1 : 0;
  }
  return judged >= kMinJudged && open >= params_.open_floor_share * judged;
}

std::optional<Hint> TrailReader::circle(const Vec2& at, double now, const LineOfSight* sight) {
  Circle& c = *circle_;
  if (c.point < 0) {   // start on the robot's side of the centre
    const Vec2 out = at - c.centre;
    c.start_angle = out.squaredNorm() > 1e-12 ? std::atan2(out.y(), out.x()) : 0.0;
    c.point = 0;
    c.point_since = now;
  }
  for (; c.point < kCirclePoints; ++c.point, c.point_since = now) {
    const Vec2 target = circle_point(c.centre, params_.circle_radius_m, c.start_angle, c.point);
    if ((target - at).norm() <= params_.reach_radius_m || now - c.point_since > params_.circle_leg_s) continue;
    if (sight && !sight->clear_to(target)) continue;
    reason_ = ReadReason::circling;
    return hint_toward(target, at);
  }
  circle_.reset();
  search_until_ = now + params_.search_s;   // exploring starts when the circle ends
  return std::nullopt;
}

std::optional<Hint> TrailReader::none(ReadReason why) {
  reason_ = why;
  return std::nullopt;
}

std::optional<Hint> TrailReader::home_in(const Trail& trail, EventId goal, const Vec2& at, const LineOfSight* sight) {
  if (params_.home_in_m <= 0.0 || homing_failed_) return std::nullopt;   // off: no work in the step
  const Place* place = trail.place(goal);
  if (!place) return std::nullopt;
  const double distance = (place->location - at).norm();
  if (distance > params_.home_in_m || (sight && !sight->clear_to(place->location)) ||
      !open_floor_round(place->location, sight))
    return std::nullopt;
  if (distance <= params_.reach_radius_m) {   // here, by this frame, and no Event: the Place is off
    homing_failed_ = true;
    return std::nullopt;
  }
  reason_ = ReadReason::home_in;
  return hint_toward(place->location, at);
}

std::optional<Hint> TrailReader::read(const Trail& trail, EventId goal, const Vec2& at, double now,
                                      const LineOfSight* sight) {
  const ReadingParams& p = params_;
  if (progress_ && ((at - progress_->at).norm() > p.forget_distance_m || now - progress_->time > p.forget_after_s))
    progress_.reset();
  const bool homing_had_failed = homing_failed_;
  if (auto home = home_in(trail, goal, at, sight)) return home;
  if (homing_failed_ && !homing_had_failed && p.circle_radius_m > 0.0)
    return search(now, ReadReason::goal_not_here, trail.place(goal)->location, sight);
  if (circle_)
    if (auto point = circle(at, now, sight)) return point;
  if (now < search_until_) return none(ReadReason::searching);
  auto hint = trail.best_crumb_near(goal, at, read_radius_);
  if (!hint || (progress_ && hint->d >= progress_->d)) {   // nothing (better) in reach: no information
    chasing_.reset();
    return none(hint ? ReadReason::no_better : ReadReason::nothing_in_reach);
  }
  if (hint->distance <= p.reach_radius_m) {
    progress_ = Progress{hint->d, at, now};
    if (hint->d < p.goal_d_s) {   // the trail says "here", yet no Event
      const Place* place = trail.place(goal);
      const bool place_near = place && (place->location - hint->target).norm() <= p.circle_radius_m + 1.0;
      return search(now, ReadReason::goal_not_here, place_near ? place->location : hint->target, sight);
    }
  }
  if (!chasing_ || hint->d < chasing_->d) {
    chasing_ = Progress{hint->d, at, now};
    chase_roam_ = 0.0;
  }
  chase_roam_ = std::max(chase_roam_, (at - chasing_->at).norm());
  const double held = now - chasing_->time;   // the hints' d stopped falling: they lie where it cannot go
  if (held > p.stuck_after_s) return search(now, ReadReason::stuck);
  if (held > p.still_after_s && chase_roam_ < p.still_radius_m) {
    // ... unless a team-mate close by holds it up (a meeting).
    const auto mate = trail.newest_near(at, p.meeting_radius_m, event_count_, true);
    if (!mate || now - *mate > p.still_after_s) return search(now, ReadReason::still);
  }
  reason_ = ReadReason::hint;
  if ((p.look_ahead_m > 0.0 || p.open_look_ahead_m > 0.0) && sight) return look_ahead(trail, goal, at, *hint, *sight);
  return hint;
}

namespace {
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}
constexpr std::size_t kLookAheadHops = 8;   // crumbs followed on from the hint (hops of up to r)
}  // namespace

bool TrailReader::open_beside_chord(const Vec2& at, const Vec2& to, const LineOfSight& sight) const {
  const Vec2 along = (to - at).normalized(), side{-along.y(), along.x()};
  for (const double share : {0.25, 0.5, 0.75}) {
    const Vec2 on_chord = at + share * (to - at);
    for (const double s : {params_.open_floor_m, -params_.open_floor_m}) {
      const auto seen = sight.sees_past(on_chord + s * side, params_.sight_tolerance_m);
      if (!seen || !*seen) return false;   // a wall, or nothing to judge by: not open floor
    }
  }
  return true;
}

Hint TrailReader::look_ahead(const Trail& trail, EventId goal, const Vec2& at, const Hint& hint,
                             const LineOfSight& sight) {
  // From the hint itself, or a crumb beyond it. A crumb more than r beyond
  // `far` from the hint is beyond `far` from the robot.
  const double far = std::max(params_.look_ahead_m, params_.open_look_ahead_m);
  trail.descend(goal, hint.target, read_radius_, kLookAheadHops, way_, far + read_radius_);
  for (std::size_t k = way_.size(); k-- > 0;) {
    const Hint& c = way_[k];
    if ((c.target - hint.target).squaredNorm() < 1e-12) break;
    const double dist = (c.target - at).norm();
    if (dist > far || !sight.clear_to(c.target)) continue;
    if (dist > params_.look_ahead_m && !open_beside_chord(at, c.target, sight)) continue;
    bool hugs = distance_to_segment(hint.target, at, c.target) <= params_.look_ahead_chord_m;
    for (std::size_t j = 0; j < k && hugs; ++j)
      hugs = distance_to_segment(way_[j].target, at, c.target) <= params_.look_ahead_chord_m;
    if (!hugs) continue;
    reason_ = ReadReason::ahead;
    const Vec2 to = c.target - at;
    return Hint{c.d, c.target, std::atan2(to.y(), to.x()), to.norm(), c.sender};
  }
  return hint;
}

}  // namespace lost::core
