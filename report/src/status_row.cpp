#include "lost/core/agent.hpp"
#include "lost/report/report.hpp"

namespace lost::report {

StatusRow status_row(const core::Agent& agent, double now, const core::RejectCounts& at_edge) {
  StatusRow s;
  const auto& events = agent.events();
  s.robot = agent.name();
  s.stamp_s = now;
  s.state = std::string(core::to_string(agent.state()));
  s.goal = events.name(agent.task().goal());
  if (const auto last = agent.task().last_event()) s.last_event = events.name(*last);   // none yet: empty
  s.last_event_s = agent.task().last_event_time();
  s.position = agent.pose().position;
  for (const auto& p : agent.trail().places()) s.places.push_back({events.name(p.event), p.location});
  for (const core::EventId e : agent.task().cycle()) s.task.push_back(events.name(e));
  const auto& c = agent.counters();
  s.trips = agent.task().trips();
  s.distance_m = agent.odometer();
  s.trails_sent = c.trails_sent;
  s.trails_received = c.trails_received;
  s.trails_merged = c.trails_merged;
  for (std::size_t k = 0; k < c.rejected.size(); ++k) {
    const std::uint64_t count = c.rejected[k] + at_edge[k];
    if (count == 0) continue;
    s.rejected += count;
    s.rejected_by_reason.emplace_back(std::string(core::to_string(static_cast<core::Reject>(k))), count);
  }
  if (const auto& h = agent.last_hint()) s.hint = StatusRow::Hint{std::string(agent.sender_name(h->sender)), h->target, h->d};
  return s;
}

}  // namespace lost::report
