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


msg::AgentStatus to_msg(const report::StatusRow& row) {
  msg::AgentStatus s;
  s.robot(row.robot);
  s.stamp(row.stamp_s);
  s.state(row.state);
  s.goal(row.goal);
  s.last_event(row.last_event);
  s.last_event_time(row.last_event_s);
  s.x(row.position.x());
  s.y(row.position.y());
  for (const auto& p : row.places) s.places().push_back(place_msg(p.event, p.location));
  for (const auto& e : row.task)
    if (s.task().size() < 16) s.task().push_back(e);
  s.trips(static_cast<std::uint32_t>(row.trips));
  s.distance(row.distance_m);
  s.trails_sent(static_cast<std::uint32_t>(row.trails_sent));
  s.trails_received(static_cast<std::uint32_t>(row.trails_received));
  s.trails_merged(static_cast<std::uint32_t>(row.trails_merged));
  for (const auto& [reason, count] : row.rejected_by_reason) {
    msg::RejectCount r;
    r.reason(reason);
    r.count(static_cast<std::uint32_t>(count));
    s.rejected().push_back(r);
  }
  if (row.hint) {
    msg::SteeringHint hint;
    hint.from_robot(row.hint->from);
    hint.x(row.hint->position.x());
    hint.y(row.hint->position.y());
    hint.d(row.hint->d);
    s.hint().push_back(hint);
  }
  s.start_time(row.started_s);
  s.outside_event(row.outside_event);
  s.outside_event_time(row.outside_event_s);
  return s;
}

msg::AgentStatus status_msg(const core::Agent& agent, double now, const core::RejectCounts& at_edge) {
  msg::AgentStatus s = to_msg(report::status_row(agent, now, at_edge));
  s.theta(agent.pose().theta);   // on the wire only: no log or page shows it
  s.trail_crumbs(static_cast<std::uint32_t>(agent.trail().crumb_count()));
  return s;
}

}  // namespace lost::dds
