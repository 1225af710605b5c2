#pragma once
// II-A.5 and II-C: the temporary trail a robot broadcasts, the checks a
// received one must pass, and how it is combined into the receiver's Trail.
//
// What a receiver does with the sender's Places (the paper leaves it open):
// it uses them only to fit the transform, and never adopts them. A robot's
// Places come from its own experience alone. An estimate taken from a
// team-mate carries the error of the transform that brought it (translation
// only, while the receiver knows one Place), and once used as an anchor it
// locks that error in: every later sender's Place is mapped onto it. In
// lost-sim a robot that adopted a source estimate 3 m off circled it for the
// rest of the run; without adoption the same run converges.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lost/core/events.hpp"
#include "lost/core/expected.hpp"
#include "lost/core/params.hpp"
#include "lost/core/trail.hpp"
#include "lost/core/transform.hpp"

namespace lost::core {

// A temporary trail as it travels between robots: names, not ids, in the
// sender's frame. robot_agent/ converts lost::msg::TrailMsg to and from this.
struct NamedPlace {
  std::string event;
  Vec2 location{0.0, 0.0};
};
struct NamedCrumb {
  std::string event;
  Vec2 location{0.0, 0.0};
  double d = 0.0;
  double t = 0.0;
};
struct TrailPacket {
  std::string robot;
  std::uint32_t seq = 0;
  double stamp = 0.0;
  std::vector<NamedPlace> places;
  std::vector<NamedCrumb> crumbs;
};

// Why a received trail was dropped. Counted per reason by every receiver.
enum class Reject : std::uint8_t {
  bad_sender,            // empty or over-long robot name
  too_many_places,
  too_many_crumbs,
  non_finite,            // NaN or infinite coordinate, d or t
  out_of_range,          // a coordinate beyond TrailLimits::max_coordinate_m, or a d beyond max_distance_s
  negative_distance,     // d < 0
  unknown_event,         // an Event the team's task does not have
  duplicate_place,       // two Places for one Event (violates II-A.4)
  degenerate_places,     // common Places too close for a well-conditioned transform, or two of the sender's Places that coincide
  implausible_scale,     // |ln scale| over the gate
  too_few_common_places, // pessimistic policy and fewer than two common Places
  throttled,             // the sender exceeds the receive rate limit (robot_agent/)
  forged_sender,         // the robot field is not the name its writer publishes as (dds/team_participant.hpp)
  undecodable,           // bytes that are not a sample of the topic's type (dds/wire_types.hpp)
  not_an_operator,       // a task Event from a writer that is not one of the robot's operators (robot_agent/)
  count_
};
constexpr std::size_t kRejectKinds = static_cast<std::size_t>(Reject::count_);
std::string_view to_string(Reject r);

using RejectCounts = std::array<std::uint64_t, kRejectKinds>;

// A received trail that passed the edge checks, with Event ids resolved.
struct CheckedTrail {
  std::vector<Place> places;
  std::vector<Crumb> crumbs;   // t_received unset
};

// Edge checks on a received packet: sizes, finiteness, ranges, known Events,
// one Place per Event. Nothing in the receiver changes.
Expected<CheckedTrail, Reject> check_packet(const TrailPacket& packet, const EventSet& events,
                                            const TrailLimits& limits);
// The same checks into `out`, whose vectors keep their capacity from one call
// to the next (a robot of a large team hears hundreds of trails a second).
// On an error, `out` is to be ignored.
std::optional<Error<Reject>> check_packet_into(const TrailPacket& packet, const EventSet& events,
                                               const TrailLimits& limits, CheckedTrail& out);

// What a merge did.
struct MergeResult {
  Similarity2 transform;
  std::size_t common_places = 0;
  std::size_t crumbs_added = 0;
};

// The transform a policy prescribes for `theirs` against `mine` (II-A.5).
Expected<Similarity2, Reject> transform_for(const Trail& mine, const CheckedTrail& theirs,
                                            MergePolicy policy, const TrailLimits& limits,
                                            std::size_t* common_out = nullptr);

// T_{i+1} = T_i u { f(X) | X in T }: every Crumb of `theirs`, through the
// transform, into `mine`, received at `now` (the Places only fit the
// transform; see above). On error `mine` is untouched.
Expected<MergeResult, Reject> merge_trail(Trail& mine, const CheckedTrail& theirs, MergePolicy policy,
                                          const TrailLimits& limits, double now);

}  // namespace lost::core
