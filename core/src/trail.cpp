#include "lost/core/trail.hpp"

#include "lost/core/transform.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace lost::core {

namespace {
// Strict ordering of candidates for II-D: lowest d, then nearest, then oldest, then position.
bool better(const Crumb& a, double dist2_a, const Crumb& b, double dist2_b) {
  return std::tie(a.d, dist2_a, a.t_received, a.location.x(), a.location.y()) <
         std::tie(b.d, dist2_b, b.t_received, b.location.x(), b.location.y());
}

Hint make_hint(const Crumb& c, const Vec2& at) {
  const Vec2 delta = c.location - at;
  return Hint{c.d, c.location, std::atan2(delta.y(), delta.x()), delta.norm(), c.sender};
}
}  // namespace

std::size_t Trail::CellKeyHash::operator()(const CellKey& k) const noexcept {
  std::uint64_t h = static_cast<std::uint64_t>(k.ix) * 0x9E3779B97F4A7C15ULL;
  h ^= static_cast<std::uint64_t>(k.iy) * 0xC2B2AE3D27D4EB4FULL + (h << 6) + (h >> 2);
  h ^= static_cast<std::uint64_t>(k.event) * 0x165667B19E3779F9ULL;
  return static_cast<std::size_t>(h ^ (h >> 31));
}

Trail::Trail(double cell_m, double decay_s, std::size_t max_crumbs)
    : cell_m_(cell_m), decay_s_(decay_s), max_crumbs_(max_crumbs) {}

Trail::Trail(const Trail& other)
    : cell_m_(other.cell_m_), decay_s_(other.decay_s_), max_crumbs_(other.max_crumbs_), places_(other.places_) {
  other.for_each_crumb([&](const Crumb& c) { add_crumb(c); });
  last_received_ = other.last_received_;
}

Trail& Trail::operator=(const Trail& other) {
  if (this != &other) *this = Trail(other);
  return *this;
}

void Trail::experience(EventId e, const Vec2& at, double now) {
  auto it = std::lower_bound(places_.begin(), places_.end(), e,
                             [](const Place& p, EventId id) { return p.event < id; });
  const Place fresh{e, at, now};
  if (it != places_.end() && it->event == e)
    *it = fresh;                 // T_{i+1} = (T_i \ P) u {[E, L]}
  else
    places_.insert(it, fresh);
}

const Place* Trail::place(EventId e) const {
  auto it = std::lower_bound(places_.begin(), places_.end(), e,
                             [](const Place& p, EventId id) { return p.event < id; });
  return (it != places_.end() && it->event == e) ? &*it : nullptr;
}

Trail::CellKey Trail::key_of(EventId e, const Vec2& p) const {
  return CellKey{static_cast<std::int64_t>(std::floor(p.x() / cell_m_)),
                 static_cast<std::int64_t>(std::floor(p.y() / cell_m_)), e};
}

void Trail::add_crumb(Crumb c) {
  c.t_received = std::max(c.t_received, last_received_);
  last_received_ = c.t_received;
  const CellKey key = key_of(c.event, c.location);
  Cell& cell = cells_[key];
  if (cell.crumbs.size() == cell.head) {   // a new cell (an emptied one is erased)
    cell.key = key;
    auto& keys = keys_of_event_[c.event];
    cell.slot = keys.size();
    keys.push_back(key);
  }
  cell.crumbs.push_back(c);
  fifo_.push_back(FifoEntry{&cell, cell.base + cell.crumbs.size() - 1});
  while (fifo_.size() > max_crumbs_) pop_oldest();
}

void Trail::pop_oldest() {
  const FifoEntry oldest = fifo_.front();
  fifo_.pop_front();
  Cell& cell = *oldest.cell;
  ++cell.head;   // the globally oldest crumb is the oldest of its cell
  if (cell.head == cell.crumbs.size()) {
    const CellKey key = cell.key;
    auto keys = keys_of_event_.find(key.event);
    const CellKey last = keys->second.back();   // takes the erased cell's slot
    if (!(last == key)) {
      keys->second[cell.slot] = last;
      cells_.at(last).slot = cell.slot;
    }
    keys->second.pop_back();
    if (keys->second.empty()) keys_of_event_.erase(keys);
    cells_.erase(key);
  } else if (cell.head >= 64 && cell.head * 2 >= cell.crumbs.size()) {
    // Compact; FIFO entries hold sequence numbers, so they stay valid.
    cell.crumbs.erase(cell.crumbs.begin(), cell.crumbs.begin() + static_cast<std::ptrdiff_t>(cell.head));
    cell.base += cell.head;
    cell.head = 0;
  }
}

std::size_t Trail::decay(double now) {
  std::size_t destroyed = 0;
  while (!fifo_.empty()) {
    const FifoEntry& oldest = fifo_.front();
    const Crumb& c = oldest.cell->at(oldest.seq);
    if (now - c.t_received <= decay_s_) break;   // "older than a" is destroyed; exactly a survives
    pop_oldest();
    ++destroyed;
  }
  return destroyed;
}

std::optional<Hint> Trail::best_crumb_near(EventId goal, const Vec2& at, double radius) const {
  const double r2 = radius * radius;
  const auto lo = key_of(goal, at - Vec2{radius, radius});
  const auto hi = key_of(goal, at + Vec2{radius, radius});
  const Crumb* best = nullptr;
  double best_d2 = 0.0;
  for (std::int64_t ix = lo.ix; ix <= hi.ix; ++ix) {
    for (std::int64_t iy = lo.iy; iy <= hi.iy; ++iy) {
      auto it = cells_.find(CellKey{ix, iy, goal});
      if (it == cells_.end()) continue;
      const Cell& cell = it->second;
      for (std::size_t i = cell.head; i < cell.crumbs.size(); ++i) {
        const Crumb& c = cell.crumbs[i];
        const double d2 = (c.location - at).squaredNorm();
        if (d2 > r2) continue;
        if (!best || better(c, d2, *best, best_d2)) {
          best = &c;
          best_d2 = d2;
        }
      }
    }
  }
  if (!best) return std::nullopt;
  return make_hint(*best, at);
}

std::optional<double> Trail::newest_near(const Vec2& at, double radius, std::size_t event_count, bool mates_only) const {
  const double r2 = radius * radius;
  std::optional<double> newest;
  for (EventId e = 0; e < event_count; ++e) {
    const auto lo = key_of(e, at - Vec2{radius, radius});
    const auto hi = key_of(e, at + Vec2{radius, radius});
    for (std::int64_t ix = lo.ix; ix <= hi.ix; ++ix)
      for (std::int64_t iy = lo.iy; iy <= hi.iy; ++iy) {
        auto it = cells_.find(CellKey{ix, iy, e});
        if (it == cells_.end()) continue;
        const Cell& cell = it->second;
        // Crumbs in a cell are in receipt order: scan from the newest.
        for (std::size_t i = cell.crumbs.size(); i-- > cell.head;) {
          const Crumb& c = cell.crumbs[i];
          if ((mates_only && c.own) || (c.location - at).squaredNorm() > r2) continue;
          if (!newest || c.t_received > *newest) newest = c.t_received;
          break;
        }
      }
  }
  return newest;
}

std::optional<Vec2> Trail::nearest_crumb(EventId e, const Vec2& at) const {
  // Rings of cells outward from `at`'s cell, until a ring lies farther than
  // the best so far; a sparse trail, whose rings would cost more lookups
  // than it has cells of `e`, gets one pass over those cells instead.
  const auto keys = keys_of_event_.find(e);
  if (keys == keys_of_event_.end()) return std::nullopt;
  const Crumb* best = nullptr;
  double best_d2 = 0.0;
  const auto consider = [&](const Cell& cell) {
    for (std::size_t i = cell.head; i < cell.crumbs.size(); ++i) {
      const Crumb& c = cell.crumbs[i];
      const double d2 = (c.location - at).squaredNorm();
      if (!best || std::tie(d2, c.t_received, c.location.x(), c.location.y()) <
                       std::tie(best_d2, best->t_received, best->location.x(), best->location.y())) {
        best = &c;
        best_d2 = d2;
      }
    }
  };
  const CellKey centre = key_of(e, at);
  std::size_t lookups = 0;
  for (std::int64_t ring = 0; lookups <= keys->second.size(); ++ring) {
    const double inner = static_cast<double>(ring - 1) * cell_m_;   // no cell of this ring is nearer
    if (best && ring >= 1 && inner * inner > best_d2) return best->location;
    for (std::int64_t ix = centre.ix - ring; ix <= centre.ix + ring; ++ix) {
      const bool edge = ix == centre.ix - ring || ix == centre.ix + ring;
      for (std::int64_t iy = centre.iy - ring; iy <= centre.iy + ring; iy += edge || ring == 0 ? 1 : 2 * ring) {
        ++lookups;
        if (auto it = cells_.find(CellKey{ix, iy, e}); it != cells_.end()) consider(it->second);
      }
    }
  }
  for (const CellKey& key : keys->second) {
    const double x0 = static_cast<double>(key.ix) * cell_m_, y0 = static_cast<double>(key.iy) * cell_m_;
    const double dx = std::max({x0 - at.x(), 0.0, at.x() - x0 - cell_m_});
    const double dy = std::max({y0 - at.y(), 0.0, at.y() - y0 - cell_m_});
    if (!best || dx * dx + dy * dy <= best_d2) consider(cells_.at(key));
  }
  if (!best) return std::nullopt;
  return best->location;
}

void Trail::transform_all(const Similarity2& t) {
  move_all([&](const Crumb& c) { return t.apply(c.location); });
}

std::optional<Hint> Trail::best_crumb_near_linear(EventId goal, const Vec2& at, double radius) const {
  const double r2 = radius * radius;
  const Crumb* best = nullptr;
  double best_d2 = 0.0;
  for_each_crumb([&](const Crumb& c) {
    if (c.event != goal) return;
    const double d2 = (c.location - at).squaredNorm();
    if (d2 > r2) return;
    if (!best || better(c, d2, *best, best_d2)) {
      best = &c;
      best_d2 = d2;
    }
  });
  if (!best) return std::nullopt;
  return make_hint(*best, at);
}

std::vector<Vec2> Trail::descend(EventId goal, const Vec2& from, double radius, std::size_t max_points) const {
  std::vector<Vec2> out;
  std::optional<Hint> h = best_crumb_near(goal, from, radius);
  while (h && out.size() < max_points) {
    out.push_back(h->target);
    const std::optional<Hint> next = best_crumb_near(goal, h->target, radius);
    if (!next || next->d >= h->d) break;
    h = next;
  }
  return out;
}

}  // namespace lost::core
