#include "lost/agent/convert.hpp"

namespace lost::agent {

msg::TrailMsg to_msg(const core::TrailPacket& packet) {
  msg::TrailMsg m;
  m.robot(packet.robot);
  m.seq(packet.seq);
  m.stamp(packet.stamp);
  for (const auto& p : packet.places) {
    msg::Place wp;
    wp.event(p.event);
    wp.x(p.location.x());
    wp.y(p.location.y());
    m.places().push_back(wp);
  }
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

msg::TripEvent to_msg(const core::report::TripRow& trip) {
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

core::report::TripRow from_msg(const msg::TripEvent& m) {
  return core::report::TripRow{m.robot().to_string(), m.index(), m.from_event().to_string(), m.to_event().to_string(),
                               m.start(), m.end(), m.distance()};
}

}  // namespace lost::agent
