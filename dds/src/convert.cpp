#include "lost/dds/convert.hpp"

namespace lost::dds {

namespace {
msg::Place place_msg(const std::string& event, const core::Vec2& at) {
  msg::Place wp;
  wp.event(event);
  wp.x(at.x());
  wp.y(at.y());
  return wp;
}
}  // namespace

msg::TrailMsg to_msg(const core::TrailPacket& packet) {
  msg::TrailMsg m;
  m.robot(packet.robot);
  m.seq(packet.seq);
  m.stamp(packet.stamp);
  for (const auto& p : packet.places) m.places().push_back(place_msg(p.event, p.location));
  for (const auto& c : packet.crumbs) {
    msg::Crumb wc;
    wc.event(c.event);
    wc.x(c.location.x());
    wc.y(c.location.y());
    wc.d(c.d);
    wc.t(c.t);
    m.crumbs().push_back(wc);
  }
  return m;
}

core::TrailPacket from_msg(const msg::TrailMsg& m) {
  core::TrailPacket p;
  p.robot = m.robot().to_string();
  p.seq = m.seq();
  p.stamp = m.stamp();
  p.places.reserve(m.places().size());
  for (const auto& wp : m.places()) p.places.push_back({wp.event().to_string(), {wp.x(), wp.y()}});
  p.crumbs.reserve(m.crumbs().size());
  for (const auto& wc : m.crumbs()) p.crumbs.push_back({wc.event().to_string(), {wc.x(), wc.y()}, wc.d(), wc.t()});
  return p;
}

msg::TripEvent to_msg(const report::TripRow& trip) {
  msg::TripEvent m;
  m.robot(trip.robot);
  m.index(trip.index);
  m.from_event(trip.from);
  m.to_event(trip.to);
  m.start(trip.start_s);
  m.end(trip.end_s);
  m.distance(trip.distance_m);
  return m;
}

report::TripRow from_msg(const msg::TripEvent& m) {
  return report::TripRow{m.robot().to_string(), m.index(), m.from_event().to_string(), m.to_event().to_string(),
                               m.start(), m.end(), m.distance()};
}

report::StatusRow from_msg(const msg::AgentStatus& m) {
  report::StatusRow s;
  s.robot = m.robot().to_string();
  s.stamp_s = m.stamp();
  s.state = m.state().to_string();
  s.goal = m.goal().to_string();
  s.last_event = m.last_event().to_string();
  s.last_event_s = m.last_event_time();
  s.position = {m.x(), m.y()};
  for (const auto& p : m.places()) s.places.push_back({p.event().to_string(), {p.x(), p.y()}});
  s.trips = m.trips();
  s.distance_m = m.distance();
  s.trails_sent = m.trails_sent();
  s.trails_received = m.trails_received();
  s.trails_merged = m.trails_merged();
  for (const auto& r : m.rejected()) {
    s.rejected += r.count();
    s.rejected_by_reason.emplace_back(r.reason().to_string(), r.count());
  }
  for (const auto& e : m.task()) s.task.push_back(e.to_string());
  s.started_s = m.start_time();
  s.outside_event = m.outside_event().to_string();
  s.outside_event_s = m.outside_event_time();
  if (!m.hint().empty()) {   // the bound is not checked on receipt (lost.idl): only the first counts
    const auto& h = m.hint().front();
    s.hint = report::StatusRow::Hint{h.from_robot().to_string(), {h.x(), h.y()}, h.d()};
  }
  return s;
}


msg::AgentStatus status_msg(const core::Agent& agent, double now, const core::RejectCounts& at_edge) {
  msg::AgentStatus s;
  const auto& ev = agent.events();
  s.robot(agent.name());
  s.stamp(now);
  s.state(std::string(core::to_string(agent.state())));
  s.goal(ev.name(agent.task().goal()));
  if (const auto last = agent.task().last_event()) s.last_event(ev.name(*last));   // none yet: empty
  s.last_event_time(agent.task().last_event_time());
  s.x(agent.pose().position.x());
  s.y(agent.pose().position.y());
  s.theta(agent.pose().theta);
  for (const auto& p : agent.trail().places()) s.places().push_back(place_msg(ev.name(p.event), p.location));
  for (const core::EventId e : agent.task().cycle())
    if (s.task().size() < 16) s.task().push_back(ev.name(e));
  const auto& c = agent.counters();
  s.trips(agent.task().trips());
  s.distance(agent.odometer());
  s.trails_sent(static_cast<std::uint32_t>(c.trails_sent));
  s.trails_received(static_cast<std::uint32_t>(c.trails_received));
  s.trails_merged(static_cast<std::uint32_t>(c.trails_merged));
  s.trail_crumbs(static_cast<std::uint32_t>(agent.trail().crumb_count()));
  for (std::size_t k = 0; k < c.rejected.size(); ++k) {
    const std::uint64_t count = c.rejected[k] + at_edge[k];
    if (count == 0) continue;
    msg::RejectCount r;
    r.reason(std::string(core::to_string(static_cast<core::Reject>(k))));
    r.count(static_cast<std::uint32_t>(count));
    s.rejected().push_back(r);
  }
  if (const auto& h = agent.last_hint()) {
    msg::SteeringHint hint;
    hint.from_robot(std::string(agent.sender_name(h->sender)));
    hint.x(h->target.x());
    hint.y(h->target.y());
    hint.d(h->d);
    s.hint().push_back(hint);
  }
  return s;
}

}  // namespace lost::dds
