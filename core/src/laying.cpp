#include "lost/core/laying.hpp"

namespace lost::core {

bool CrumbClock::due(double now, double odometer) {
  if (now - last_time_ < period_) return false;
  const bool moved = odometer - last_odometer_ >= min_move_;
  last_time_ = now;
  last_odometer_ = odometer;
  return moved;
}

std::vector<Crumb> crumbs_to_drop(const TaskCycle& task, const Trail& trail, const Vec2& at, double now,
                                  bool crumb_per_event) {
  std::vector<Crumb> out;
  if (!crumb_per_event) {
    if (const auto e = task.last_event()) out.push_back(Crumb{*e, at, now - task.last_event_time(), now, now});
    return out;
  }
  for (const Place& p : trail.places()) {
    if (auto t = task.last_time_of(p.event)) out.push_back(Crumb{p.event, at, now - *t, now, now});
  }
  return out;
}

TrailPacket temporary_trail(const std::string& robot, std::uint32_t seq, double now, const Trail& trail,
                            const std::vector<Crumb>& crumbs, const EventSet& events) {
  TrailPacket packet;
  packet.robot = robot;
  packet.seq = seq;
  packet.stamp = now;
  packet.places.reserve(trail.places().size());
  for (const Place& p : trail.places()) packet.places.push_back(NamedPlace{events.name(p.event), p.location});
  packet.crumbs.reserve(crumbs.size());
  for (const Crumb& c : crumbs) packet.crumbs.push_back(NamedCrumb{events.name(c.event), c.location, c.d, c.t_created});
  return packet;
}

}  // namespace lost::core
