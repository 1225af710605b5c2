#include "lost/core/trail.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace lost::core {

namespace {
// Strict ordering of candidates for II-D: lowest d, then nearest, then oldest, then position.
struct Candidate {
  float d;
  double dist2;
  float t_received;
  Vec2 location;
  std::uint16_t sender;
  bool better_than(const Candidate& o) const {
    return std::tie(d, dist2, t_received, location.x(), location.y()) <
           std::tie(o.d, o.dist2, o.t_received, o.location.x(), o.location.y());
  }
};

Hint make_hint(const Candidate& c, const Vec2& at) {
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
    : cell_m_(cell_m), decay_s_(decay_s),
      max_crumbs_(std::min(max_crumbs, kMaxCrumbs)),
      step_(cell_m / 65535.0) {
  static_assert(sizeof(Stored) == 16, "a large team's trails are sized by it (add_crumb)");
  static_assert(sizeof(Cell) == 20, "a large team's robots hold thousands of cells");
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
  // Cells past 32 bits (3e9 m in 1.5 m cells) hold what lies beyond in their
  // edge cell; fmax also takes a NaN there.
  const auto index = [&](double v) {
    constexpr double lo = std::numeric_limits<std::int32_t>::min(), hi = std::numeric_limits<std::int32_t>::max();
    return static_cast<std::int32_t>(std::fmin(std::fmax(std::floor(v / cell_m_), lo), hi));
  };
  return CellKey{index(p.x()), index(p.y()), e};
}

void Trail::add_crumb(Crumb c) {
  const float t_received = std::max(static_cast<float>(c.t_received), last_received_);
  last_received_ = t_received;
  const CellKey key = key_of(c.event, c.location);
  std::uint32_t id = find_cell(key);
  if (id == FlatIndex::kNone) {
    if (free_cells_.empty()) {
      id = static_cast<std::uint32_t>(cells_.size());
      cells_.emplace_back();
    } else {
      id = free_cells_.back();
      free_cells_.pop_back();
    }
    index_.insert(CellKeyHash{}(key), id);
    if (cells_of_event_.size() <= c.event) cells_of_event_.resize(c.event + std::size_t{1});
    auto& of_event = cells_of_event_[c.event];
    cells_[id].key = key;
    cells_[id].slot = static_cast<std::uint32_t>(of_event.size());
    cells_[id].newest = ring_.front_seq() - 1;   // not live: the cell is empty
    of_event.push_back(id);
  }
  // Within the cell's closed square, as the sparse search in nearest_crumb() assumes.
  const Vec2 offset = c.location - corner(key);
  const auto inside = [&](double v) { return static_cast<std::uint16_t>(std::clamp(std::lround(v / step_), 0L, 65535L)); };
  const std::uint32_t sender = c.sender <= kMaxStoredSender ? c.sender : kStoredUnknown;
  Cell& cell = cells_[id];
  const std::uint32_t seq = ring_.front_seq() + static_cast<std::uint32_t>(ring_.size());
  // Both live, so at most ring_.size() <= kMaxCrumbs apart: the gap fits.
  const std::uint32_t back = empty_cell(cell) ? 0 : seq - cell.newest;
  ring_.push_back(Stored{inside(offset.x()), inside(offset.y()), static_cast<float>(c.d), t_received, back, c.own, sender});
  cell.newest = seq;
  if (c.own) own_created_.push_back(OwnCreated{seq, c.t_created});
  while (ring_.size() > max_crumbs_) pop_oldest();
}

std::vector<Crumb> Trail::crumbs_in_order() const {
  std::vector<Crumb> all(ring_.size());
  for (const Cell& cell : cells_) {
    if (cell.slot == kFreeCell) continue;
    const Vec2 base = corner(cell.key);
    for_crumbs_of(cell, [&](std::uint32_t seq, const Stored& s) {
      all[seq - ring_.front_seq()] =
          Crumb{cell.key.event, base + offset(s), s.d, 0.0, s.t_received, s.own != 0, sender_of(s)};
      return true;
    });
  }
  for (const OwnCreated& o : own_created_) all[o.seq - ring_.front_seq()].t_created = o.t_created;
  return all;
}

void Trail::pop_oldest() {
  if (ring_.front().own && !own_created_.empty() && own_created_.front().seq == ring_.front_seq()) own_created_.pop_front();
  ring_.pop_front();
  // Two cells looked at per crumb gone: every cell is looked at while half
  // as many crumbs go as there are cells, so empty ones never pile up.
  sweep_cells(2);
}

void Trail::sweep_cells(std::size_t count) {
  for (std::size_t i = 0; i < count && !cells_.empty(); ++i) {
    if (sweep_at_ >= cells_.size()) sweep_at_ = 0;
    const std::uint32_t id = static_cast<std::uint32_t>(sweep_at_++);
    Cell& cell = cells_[id];
    if (cell.slot == kFreeCell || !empty_cell(cell)) continue;
    auto& of_event = cells_of_event_[cell.key.event];
    const std::uint32_t last = of_event.back();   // takes the freed cell's slot
    of_event[cell.slot] = last;
    cells_[last].slot = cell.slot;
    of_event.pop_back();
    index_.erase(CellKeyHash{}(cell.key), [&](std::uint32_t other) { return other == id; });
    cell.slot = kFreeCell;
    free_cells_.push_back(id);
  }
}

std::size_t Trail::decay(double now) {
  std::size_t destroyed = 0;
  while (!ring_.empty() && now - static_cast<double>(ring_.front().t_received) > decay_s_) {
    pop_oldest();   // "older than a" is destroyed; exactly a survives
    ++destroyed;
  }
  return destroyed;
}

template <class F>
void Trail::for_cells_near(EventId e, const Vec2& at, double radius, F&& visit) const {
  const auto lo = key_of(e, at - Vec2{radius, radius});
  const auto hi = key_of(e, at + Vec2{radius, radius});
  for (std::int64_t ix = lo.ix; ix <= hi.ix; ++ix)
    for (std::int64_t iy = lo.iy; iy <= hi.iy; ++iy)
      if (const std::uint32_t id = find_cell(ix, iy, e); id != FlatIndex::kNone) visit(cells_[id]);
}

std::optional<Hint> Trail::best_crumb_near(EventId goal, const Vec2& at, double radius) const {
  const double r2 = radius * radius;
  std::optional<Candidate> best;
  for_cells_near(goal, at, radius, [&](const Cell& cell) {
    const Vec2 base = corner(cell.key);
    for_crumbs_of(cell, [&](std::uint32_t, const Stored& s) {
      const Vec2 where = base + offset(s);
      const Candidate c{s.d, (where - at).squaredNorm(), s.t_received, where, sender_of(s)};
      // Newest first, so an exact tie goes to the older crumb, as in the linear scan.
      if (c.dist2 <= r2 && (!best || !best->better_than(c))) best = c;
      return true;
    });
  });
  if (!best) return std::nullopt;
  return make_hint(*best, at);
}

std::optional<double> Trail::newest_near(const Vec2& at, double radius, std::size_t event_count, bool mates_only) const {
  const double r2 = radius * radius;
  std::optional<double> newest;
  for (EventId e = 0; e < event_count; ++e)
    for_cells_near(e, at, radius, [&](const Cell& cell) {
      const Vec2 base = corner(cell.key);
      for_crumbs_of(cell, [&](std::uint32_t, const Stored& s) {   // newest first: the first in reach is the cell's answer
        if (newest && s.t_received <= *newest) return false;   // and none after it is newer than the answer so far
        if ((mates_only && s.own) || (base + offset(s) - at).squaredNorm() > r2) return true;
        newest = s.t_received;
        return false;
      });
    });
  return newest;
}

std::optional<Vec2> Trail::nearest_crumb(EventId e, const Vec2& at) const {
  // Rings of cells outward from `at`'s cell, until a ring lies farther than
  // the best so far; a sparse trail, whose rings would cost more lookups
  // than it has cells of `e`, gets one pass over those cells instead.
  if (e >= cells_of_event_.size() || cells_of_event_[e].empty()) return std::nullopt;
  const auto& of_event = cells_of_event_[e];
  std::optional<Candidate> best;
  const auto consider = [&](const Cell& cell) {
    const Vec2 base = corner(cell.key);
    for_crumbs_of(cell, [&](std::uint32_t, const Stored& s) {
      const Vec2 where = base + offset(s);
      const double d2 = (where - at).squaredNorm();
      // Newest first, so an exact tie goes to the older crumb.
      if (!best || std::tie(d2, s.t_received, where.x(), where.y()) <=
                       std::tie(best->dist2, best->t_received, best->location.x(), best->location.y()))
        best = Candidate{s.d, d2, s.t_received, where, sender_of(s)};
      return true;
    });
  };
  const CellKey centre = key_of(e, at);
  std::size_t lookups = 0;
  for (std::int64_t ring = 0; lookups <= of_event.size(); ++ring) {
    const double inner = static_cast<double>(ring - 1) * cell_m_;   // no cell of this ring is nearer
    if (best && ring >= 1 && inner * inner > best->dist2) return best->location;
    for (std::int64_t ix = centre.ix - ring; ix <= centre.ix + ring; ++ix) {
      const bool edge = ix == centre.ix - ring || ix == centre.ix + ring;
      for (std::int64_t iy = centre.iy - ring; iy <= centre.iy + ring; iy += edge || ring == 0 ? 1 : 2 * ring) {
        ++lookups;
        if (const std::uint32_t id = find_cell(ix, iy, e); id != FlatIndex::kNone) consider(cells_[id]);
      }
    }
  }
  for (const std::uint32_t id : of_event) {
    const Vec2 c0 = corner(cells_[id].key);
    const double dx = std::max({c0.x() - at.x(), 0.0, at.x() - c0.x() - cell_m_});
    const double dy = std::max({c0.y() - at.y(), 0.0, at.y() - c0.y() - cell_m_});
    if (!best || dx * dx + dy * dy <= best->dist2) consider(cells_[id]);
  }
  if (!best) return std::nullopt;
  return best->location;
}

std::optional<Hint> Trail::best_crumb_near_linear(EventId goal, const Vec2& at, double radius) const {
  const double r2 = radius * radius;
  std::optional<Candidate> best;
  for_each_crumb([&](const Crumb& crumb) {
    if (crumb.event != goal) return;
    const Candidate c{static_cast<float>(crumb.d), (crumb.location - at).squaredNorm(),
                      static_cast<float>(crumb.t_received), crumb.location, crumb.sender};
    if (c.dist2 <= r2 && (!best || c.better_than(*best))) best = c;
  });
  if (!best) return std::nullopt;
  return make_hint(*best, at);
}

void Trail::descend(EventId goal, const Vec2& from, double radius, std::size_t max_points, std::vector<Hint>& out,
                    double max_from) const {
  out.clear();
  std::optional<Hint> h = best_crumb_near(goal, from, radius);
  while (h && out.size() < max_points) {
    out.push_back(*h);
    if ((h->target - from).squaredNorm() > max_from * max_from) break;
    const std::optional<Hint> next = best_crumb_near(goal, h->target, radius);
    if (!next || next->d >= h->d) break;
    h = next;
  }
}

}  // namespace lost::core
