#include "lost/core/team_mates.hpp"

#include <algorithm>
#include <cmath>

namespace lost::core {

namespace {
constexpr std::size_t kMaxMates = 256;
constexpr double kSameEventS = 1.0;   // one Event seen in crumbs dropped at different times
}  // namespace

bool TeamMates::hear(const std::string& name, const CheckedTrail& trail) {
  auto it = mates_.find(name);
  if (it == mates_.end()) {
    if (mates_.size() >= kMaxMates) return false;
    it = mates_.emplace(name, Mate{}).first;
  }
  Mate& mate = it->second;
  const bool knew = mate.knows_frame();
  mate.places = trail.places;
  for (const Crumb& c : trail.crumbs) {
    const double at = c.t_created - c.d;
    const auto [seen, first] = mate.event_at.try_emplace(c.event, at);   // no node made for a known Event
    if (!first && std::abs(seen->second - at) > kSameEventS) mate.looped = true;
  }
  return !knew && mate.knows_frame();
}

bool TeamMates::any_knows_frame() const {
  return std::any_of(mates_.begin(), mates_.end(), [](const auto& m) { return m.second.knows_frame(); });
}

std::optional<double> TeamMates::bearing(EventId from, EventId to, double min_baseline_m) const {
  Vec2 sum{0.0, 0.0};
  for (const auto& [name, mate] : mates_) {
    if (!mate.knows_frame()) continue;
    const Place* a = nullptr;
    const Place* b = nullptr;
    for (const Place& p : mate.places) {
      if (p.event == from) a = &p;
      if (p.event == to) b = &p;
    }
    if (a && b && (b->location - a->location).norm() >= min_baseline_m) sum += (b->location - a->location).normalized();
  }
  if (sum.norm() < 1e-9) return std::nullopt;
  return std::atan2(sum.y(), sum.x());
}

std::optional<Vec2> TeamMates::goal_through(EventId goal, const Trail& own) const {
  Vec2 sum{0.0, 0.0};
  int n = 0;
  for (const auto& [name, mate] : mates_) {
    if (!mate.knows_frame()) continue;
    const auto& places = mate.places;
    const auto at = std::find_if(places.begin(), places.end(), [&](const Place& p) { return p.event == goal; });
    if (at == places.end()) continue;
    for (const Place& p : places)
      if (const Place* mine = own.place(p.event); mine && p.event != goal) {
        sum += at->location - p.location + mine->location;
        ++n;
        break;
      }
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

}  // namespace lost::core
