#include "lost/core/merge.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace lost::core {

namespace {
constexpr std::size_t kMaxNameLength = 32;   // lost.idl MAX_NAME

bool in_range(const Vec2& p, const TrailLimits& limits) {
  return std::abs(p.x()) <= limits.max_coordinate_m && std::abs(p.y()) <= limits.max_coordinate_m;
}
Error<Reject> fail(Reject r) { return Error<Reject>{r, std::string(to_string(r))}; }
}  // namespace

std::string_view to_string(Reject r) {
  switch (r) {
    case Reject::bad_sender: return "bad_sender";
    case Reject::too_many_places: return "too_many_places";
    case Reject::too_many_crumbs: return "too_many_crumbs";
    case Reject::non_finite: return "non_finite";
    case Reject::out_of_range: return "out_of_range";
    case Reject::negative_distance: return "negative_distance";
    case Reject::unknown_event: return "unknown_event";
    case Reject::duplicate_place: return "duplicate_place";
    case Reject::degenerate_places: return "degenerate_places";
    case Reject::implausible_scale: return "implausible_scale";
    case Reject::too_few_common_places: return "too_few_common_places";
    case Reject::throttled: return "throttled";
    case Reject::forged_sender: return "forged_sender";
    case Reject::undecodable: return "undecodable";
    case Reject::not_an_operator: return "not_an_operator";
    case Reject::count_: break;
  }
  return "unknown";
}

Expected<CheckedTrail, Reject> check_packet(const TrailPacket& packet, const EventSet& events,
                                            const TrailLimits& limits) {
  CheckedTrail out;
  if (auto error = check_packet_into(packet, events, limits, out)) return std::move(*error);
  return out;
}

std::optional<Error<Reject>> check_packet_into(const TrailPacket& packet, const EventSet& events,
                                               const TrailLimits& limits, CheckedTrail& out) {
  out.places.clear();
  out.crumbs.clear();
  if (packet.robot.empty() || packet.robot.size() > kMaxNameLength) return fail(Reject::bad_sender);
  if (packet.places.size() > limits.max_places) return fail(Reject::too_many_places);
  if (packet.crumbs.size() > limits.max_crumbs) return fail(Reject::too_many_crumbs);

  for (const auto& p : packet.places) {
    if (!is_finite(p.location)) return fail(Reject::non_finite);
    if (!in_range(p.location, limits)) return fail(Reject::out_of_range);
    const auto id = events.find(p.event);
    if (!id) return fail(Reject::unknown_event);
    for (const auto& seen : out.places) {
      if (seen.event == *id) return fail(Reject::duplicate_place);
      // Two Events where the sender stood still: a receiver that shares one of
      // them would fit a translation on it and take the other as a lure.
      if ((seen.location - p.location).norm() < limits.min_place_separation_m) return fail(Reject::degenerate_places);
    }
    out.places.push_back(Place{*id, p.location, 0.0});
  }
  for (const auto& c : packet.crumbs) {
    if (!is_finite(c.location) || !std::isfinite(c.d) || !std::isfinite(c.t)) return fail(Reject::non_finite);
    if (!in_range(c.location, limits)) return fail(Reject::out_of_range);
    if (c.d < 0.0) return fail(Reject::negative_distance);
    if (c.d > limits.max_distance_s) return fail(Reject::out_of_range);
    const auto id = events.find(c.event);
    if (!id) return fail(Reject::unknown_event);
    out.crumbs.push_back(Crumb{*id, c.location, c.d, c.t, 0.0});
  }
  std::sort(out.places.begin(), out.places.end(),
            [](const Place& a, const Place& b) { return a.event < b.event; });
  return std::nullopt;
}

Expected<Similarity2, Reject> transform_for(const Trail& mine, const CheckedTrail& theirs,
                                            MergePolicy policy, const TrailLimits& limits,
                                            std::size_t* common_out) {
  // On the stack: every received trail is fitted, and a trail has few Places.
  std::array<PlacePair, 16> few;
  std::vector<PlacePair> many(theirs.places.size() > few.size() ? theirs.places.size() : 0);
  PlacePair* const out = many.empty() ? few.data() : many.data();
  std::size_t n = 0;
  for (const auto& theirs_place : theirs.places)
    if (const Place* own = mine.place(theirs_place.event)) out[n++] = PlacePair{theirs_place.location, own->location};
  const std::span<const PlacePair> pairs(out, n);
  if (common_out) *common_out = pairs.size();

  if (policy == MergePolicy::none) return Similarity2::identity();
  if (pairs.size() < 2) {
    if (policy == MergePolicy::pessimistic) return fail(Reject::too_few_common_places);
    if (pairs.empty()) return Similarity2::identity();   // optimistic: frames assumed the same
  }
  auto fit = similarity_from_places(pairs, limits);
  if (!fit) {
    const Reject r = fit.error().code == TransformError::implausible_scale ? Reject::implausible_scale
                                                                          : Reject::degenerate_places;
    return Error<Reject>{r, fit.error().message};
  }
  return fit.value();
}

Expected<MergeResult, Reject> merge_trail(Trail& mine, const CheckedTrail& theirs, MergePolicy policy,
                                          const TrailLimits& limits, double now) {
  MergeResult result;
  auto transform = transform_for(mine, theirs, policy, limits, &result.common_places);
  if (!transform) return transform.error();
  result.transform = transform.value();

  // A transform may carry a valid point out of range; check before anything
  // changes (mapping a point twice costs less than keeping the mapped ones).
  const Similarity2::Linear map = result.transform.linear();
  for (const auto& c : theirs.crumbs)
    if (!in_range(map(c.location), limits)) return fail(Reject::out_of_range);

  for (const Crumb& theirs_crumb : theirs.crumbs) {
    Crumb c = theirs_crumb;
    c.location = map(theirs_crumb.location);
    c.t_received = now;
    mine.add_crumb(c);
    ++result.crumbs_added;
  }
  return result;
}

}  // namespace lost::core
