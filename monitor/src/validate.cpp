#include "lost/monitor/validate.hpp"

#include <cmath>

#include "lost/core/events.hpp"

namespace lost::monitor {

std::string_view to_string(Invalid reason) {
  switch (reason) {
    case Invalid::bad_name: return "bad_name";
    case Invalid::non_finite: return "non_finite";
    case Invalid::out_of_range: return "out_of_range";
    case Invalid::too_many_places: return "too_many_places";
    case Invalid::duplicate_place: return "duplicate_place";
  }
  return "unknown";
}

std::optional<Invalid> check_trip(const report::TripRow& t) {
  if (!core::is_plain_name(t.robot) || !core::is_plain_name(t.from) || !core::is_plain_name(t.to))
    return Invalid::bad_name;
  if (!std::isfinite(t.start_s) || !std::isfinite(t.end_s) || !std::isfinite(t.distance_m)) return Invalid::non_finite;
  if (t.end_s < t.start_s || t.distance_m < 0.0) return Invalid::out_of_range;
  return std::nullopt;
}

std::optional<Invalid> check_status(const report::StatusRow& s, const core::TrailLimits& limits) {
  if (!core::is_plain_name(s.robot)) return Invalid::bad_name;
  for (const auto* name : {&s.state, &s.goal, &s.last_event, &s.outside_event})
    if (!name->empty() && !core::is_plain_name(*name)) return Invalid::bad_name;
  if (!std::isfinite(s.stamp_s) || !std::isfinite(s.last_event_s) || !std::isfinite(s.distance_m) ||
      !core::is_finite(s.position) || !std::isfinite(s.started_s) || !std::isfinite(s.outside_event_s))
    return Invalid::non_finite;
  if (s.hint) {
    if (!s.hint->from.empty() && !core::is_plain_name(s.hint->from)) return Invalid::bad_name;
    if (!core::is_finite(s.hint->position) || !std::isfinite(s.hint->d)) return Invalid::non_finite;
    if (std::abs(s.hint->position.x()) > limits.max_coordinate_m || std::abs(s.hint->position.y()) > limits.max_coordinate_m)
      return Invalid::out_of_range;
  }
  for (const auto& [reason, count] : s.rejected_by_reason)
    if (!core::is_plain_name(reason)) return Invalid::bad_name;
  if (s.distance_m < 0.0 || s.started_s > s.stamp_s) return Invalid::out_of_range;
  if (s.places.size() > limits.max_places) return Invalid::too_many_places;
  for (std::size_t i = 0; i < s.places.size(); ++i) {
    const auto& p = s.places[i];
    if (!core::is_plain_name(p.event)) return Invalid::bad_name;
    if (!core::is_finite(p.location)) return Invalid::non_finite;
    if (std::abs(p.location.x()) > limits.max_coordinate_m || std::abs(p.location.y()) > limits.max_coordinate_m)
      return Invalid::out_of_range;
    for (std::size_t j = 0; j < i; ++j)
      if (s.places[j].event == p.event) return Invalid::duplicate_place;
  }
  return std::nullopt;
}

}  // namespace lost::monitor
