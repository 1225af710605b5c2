#pragma once
// The monitor's edge checks on trips and statuses from the network (trails go
// through core::check_packet, as in the agents). Names must be plain
// (core::is_plain_name) so that every log and table carries them as they are.
#include <optional>
#include <string_view>

#include "lost/core/params.hpp"
#include "lost/report/report.hpp"

namespace lost::monitor {

enum class Invalid {
  bad_name,         // robot or Event name empty, over 32 characters, or not plain
  non_finite,       // NaN or infinite time, distance or coordinate
  out_of_range,     // negative distance, end before start, coordinate beyond the limit
  too_many_places,
  duplicate_place,
};
std::string_view to_string(Invalid reason);

std::optional<Invalid> check_trip(const report::TripRow& trip);
std::optional<Invalid> check_status(const report::StatusRow& status, const core::TrailLimits& limits);

}  // namespace lost::monitor
