#include "lost/core/reading.hpp"

#include <algorithm>

namespace lost::core {

const char* to_string(ReadReason r) {
  switch (r) {
    case ReadReason::hint: return "hint";
    case ReadReason::nothing_in_reach: return "nothing_in_reach";
    case ReadReason::no_better: return "no_better";
    case ReadReason::searching: return "searching";
    case ReadReason::goal_not_here: return "goal_not_here";
    case ReadReason::stuck: return "stuck";
    case ReadReason::still: return "still";
  }
  return "unknown";
}

void TrailReader::new_goal() {
  progress_.reset();
  chasing_.reset();
  search_until_ = -1e300;
}

std::optional<Hint> TrailReader::search(double now, ReadReason why) {
  search_until_ = now + params_.search_s;
  progress_.reset();
  chasing_.reset();
  return none(why);
}

std::optional<Hint> TrailReader::none(ReadReason why) {
  reason_ = why;
  return std::nullopt;
}

std::optional<Hint> TrailReader::read(const Trail& trail, EventId goal, const Vec2& at, double now) {
  const ReadingParams& p = params_;
  if (progress_ && ((at - progress_->at).norm() > p.forget_distance_m || now - progress_->time > p.forget_after_s))
    progress_.reset();
  if (now < search_until_) return none(ReadReason::searching);
  auto hint = trail.best_crumb_near(goal, at, read_radius_);
  if (!hint || (progress_ && hint->d >= progress_->d)) {   // nothing (better) in reach: no information
    chasing_.reset();
    return none(hint ? ReadReason::no_better : ReadReason::nothing_in_reach);
  }
  if (hint->distance <= p.reach_radius_m) {
    progress_ = Progress{hint->d, at, now};
    if (hint->d < p.goal_d_s) return search(now, ReadReason::goal_not_here);   // the trail says "here", yet no Event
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
  return hint;
}

}  // namespace lost::core
