#pragma once
// II-A.1 to II-A.4, II-B and II-D: one robot's Trail, the Places and Crumbs it
// holds in its own localization space, their decay, and the reading query.
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "lost/core/events.hpp"
#include "lost/core/flat_index.hpp"
#include "lost/core/geometry.hpp"
#include "lost/core/seq_ring.hpp"

namespace lost::core {

// [E, L]: where this robot believes Event E happens.
struct Place {
  EventId event = 0;
  Vec2 location{0.0, 0.0};
  double stamp = 0.0;         // robot time it was set
};

// [P, L, d, t]: at L, Place P was d away (seconds since its Event); created at t.
// The value a Trail takes and hands out; it keeps each more compactly (see
// Trail::add_crumb). The constructor keeps the paper's order.
struct Crumb {
  Vec2 location{0.0, 0.0};
  double d = 0.0;
  double t_created = 0.0;     // the creator's clock: compared only with its other crumbs
  double t_received = 0.0;    // this robot's clock: decay counts from here
  EventId event = 0;
  std::uint16_t sender = 0;   // who dropped it, as its holder numbers its senders (Agent::sender_name)
  bool own = false;           // dropped by this robot (its path says where; see Agent)

  Crumb() = default;
  Crumb(EventId event_, const Vec2& location_, double d_, double t_created_ = 0.0, double t_received_ = 0.0,
        bool own_ = false, std::uint16_t sender_ = 0)
      : location(location_), d(d_), t_created(t_created_), t_received(t_received_), event(event_), sender(sender_),
        own(own_) {}
};

// II-D: the reading's answer. d_T is `d`; theta_T is `heading` (frame angle from
// the query point to `target`). No answer is the paper's d_T = -1.
struct Hint {
  double d = 0.0;
  Vec2 target{0.0, 0.0};
  double heading = 0.0;
  double distance = 0.0;      // from the query point to `target`
  std::uint16_t sender = 0;   // the crumb's Crumb::sender
};

class Trail {
 public:
  // cell_m sizes the spatial index (the read radius is the natural choice);
  // decay_s is a; max_crumbs bounds memory, the oldest crumbs going first. It
  // is held to kMaxCrumbs, so that the gap between two live crumbs' numbers fits Stored::back.
  Trail(double cell_m, double decay_s, std::size_t max_crumbs);
  static constexpr std::size_t kMaxCrumbs = (std::size_t{1} << 23) - 1;
  static constexpr std::uint16_t kMaxStoredSender = 254;
  static constexpr std::uint16_t kUnknownSender = 0xFFFF;

  // --- Places (II-A.4: at most one Place per Event) ---
  // This robot experienced `e` at `at`: replaces any Place for `e`.
  void experience(EventId e, const Vec2& at, double now);
  const Place* place(EventId e) const;
  std::span<const Place> places() const { return places_; }   // sorted by Event

  // --- Crumbs ---
  // Adds a crumb already in this frame. `t_received` is forced monotone so the
  // decay order stays the insertion order.
  // A robot of a large team holds tens of thousands of crumbs, so the Trail
  // keeps each in 16 bytes: its location within its cell in two 16-bit
  // steps (cell_m / 65535: 23 micrometres in a 1.5 m cell), d and the
  // receipt time as floats (to a millisecond over hours), and one word for
  // its own flag, its sender and how far back in receipt order the crumb
  // before it in its cell lies. A sender above kMaxStoredSender comes back as
  // kUnknownSender. A team-mate's t_created is not kept (it is the sender's
  // clock, which only the packet's reader uses); this robot's own crumbs keep
  // theirs, which says where its path was.
  void add_crumb(Crumb c);
  // II-B: destroys every crumb whose age since receipt exceeds a. Returns how many.
  std::size_t decay(double now);
  std::size_t crumb_count() const { return ring_.size(); }
  std::size_t max_crumbs() const { return max_crumbs_; }
  // Cells in use, the empty ones among them until they are swept: with the
  // crumbs, the Trail's memory.
  std::size_t cell_count() const { return cells_.size() - free_cells_.size(); }
  // A crumb's location comes back within half of this of what was added.
  double location_step() const { return step_; }

  // II-D: among crumbs of Event `goal` within `radius` of `at`, the one with the
  // lowest d. Ties break by distance to `at`, then by age, then by position,
  // so the answer never depends on hash order.
  std::optional<Hint> best_crumb_near(EventId goal, const Vec2& at, double radius) const;
  // The same answer by a scan of every crumb: the reference the index is tested
  // and benchmarked against.
  std::optional<Hint> best_crumb_near_linear(EventId goal, const Vec2& at, double radius) const;

  // The trail toward `goal` as a robot at `from` would follow it: from the best
  // crumb within `radius`, the best within `radius` of that, while d falls,
  // up to `max_points` and ending with the first crumb farther than `max_from`
  // from `from`, into `out` (cleared first; each hint's distance is from the
  // point before it). The reader looks ahead along it; a driver shows it (RViz).
  void descend(EventId goal, const Vec2& from, double radius, std::size_t max_points, std::vector<Hint>& out,
               double max_from = std::numeric_limits<double>::infinity()) const;

  // The location of the crumb of Event `e` nearest `at`, at any distance (ties
  // break by age, then by position): where a trail to `e` comes closest.
  std::optional<Vec2> nearest_crumb(EventId e, const Vec2& at) const;

  // The newest receipt time among crumbs of any Event within `radius` of `at`;
  // with mates_only, among team-mates' crumbs alone (not this robot's own).
  std::optional<double> newest_near(const Vec2& at, double radius, std::size_t event_count,
                                    bool mates_only = false) const;

  // Moves every crumb to `where(crumb)` (the Places stay: they are the
  // anchors). Receipt order, and so decay, is kept.
  template <class F>
  void move_all(F&& where);

  // Visits every live crumb, oldest first, as a Crumb (t_created is 0 for a
  // team-mate's; see add_crumb).
  template <class F>
  void for_each_crumb(F&& f) const;

 private:
  struct CellKey {
    std::int32_t ix, iy;
    EventId event;
    bool operator==(const CellKey&) const = default;
  };
  struct CellKeyHash {
    std::size_t operator()(const CellKey& k) const noexcept;
  };
  // One crumb as kept: 16 bytes. Its cell is not stored: a crumb is reached
  // through its cell's list, and the ring's order alone says when it decays.
  struct Stored {
    std::uint16_t dx, dy;       // from its cell's corner, in steps of step_
    float d;
    float t_received;
    std::uint32_t back : 23;    // its number minus that of the crumb before it in its cell; 0: none live
    std::uint32_t own : 1;
    std::uint32_t sender : 8;   // kStoredUnknown for a sender above kMaxStoredSender
  };
  static constexpr std::uint32_t kStoredUnknown = 255;
  static std::uint16_t sender_of(const Stored& s) {
    return s.sender == kStoredUnknown ? kUnknownSender : static_cast<std::uint16_t>(s.sender);
  }
  // A cell's crumbs are a list through Stored::back, newest first; the live
  // ones are a prefix of it, since the ring's live numbers are one run. A
  // cell whose newest crumb has decayed is empty; sweep_cells() frees it.
  struct Cell {
    CellKey key;
    std::uint32_t newest = 0;   // its newest crumb's number in ring_
    std::uint32_t slot = 0;     // its place in cells_of_event_[key.event]; kFreeCell when unused
  };
  static constexpr std::uint32_t kFreeCell = 0xFFFFFFFFu;
  struct OwnCreated {
    std::uint32_t seq;
    double t_created;
  };

  CellKey key_of(EventId e, const Vec2& p) const;
  std::uint32_t find_cell(const CellKey& k) const {   // its index in cells_, or FlatIndex::kNone
    return index_.find(CellKeyHash{}(k), [&](std::uint32_t id) { return cells_[id].key == k; });
  }
  std::uint32_t find_cell(std::int64_t ix, std::int64_t iy, EventId e) const {   // a search's cell, past 32 bits none
    constexpr std::int64_t lo = std::numeric_limits<std::int32_t>::min(), hi = std::numeric_limits<std::int32_t>::max();
    if (ix < lo || ix > hi || iy < lo || iy > hi) return FlatIndex::kNone;
    return find_cell(CellKey{static_cast<std::int32_t>(ix), static_cast<std::int32_t>(iy), e});
  }
  Vec2 corner(const CellKey& k) const { return Vec2{static_cast<double>(k.ix) * cell_m_, static_cast<double>(k.iy) * cell_m_}; }
  Vec2 offset(const Stored& s) const { return Vec2{s.dx * step_, s.dy * step_}; }
  bool live(std::uint32_t seq) const { return seq - ring_.front_seq() < ring_.size(); }   // wrapping
  bool empty_cell(const Cell& cell) const { return !live(cell.newest); }
  template <class F>
  void for_cells_near(EventId e, const Vec2& at, double radius, F&& visit) const;
  // Visits a cell's live crumbs newest first, as (number, crumb), while `visit` returns true.
  template <class F>
  void for_crumbs_of(const Cell& cell, F&& visit) const {
    const std::uint32_t front = ring_.front_seq();
    const std::size_t size = ring_.size();
    for (std::uint32_t seq = cell.newest; seq - front < size;) {   // live(seq), held in registers
      const Stored& s = ring_.at(seq);
      if (!visit(seq, s) || s.back == 0) return;
      seq -= s.back;
    }
  }
  // Every live crumb, oldest first: found through the cells, put back in receipt order.
  std::vector<Crumb> crumbs_in_order() const;
  void pop_oldest();
  void sweep_cells(std::size_t count);    // frees the empty ones among the next `count` cells

  double cell_m_;
  double decay_s_;
  std::size_t max_crumbs_;
  double step_;                 // a stored offset's unit: cell_m / 65535, so 65535 steps end on the cell's far side
  float last_received_ = std::numeric_limits<float>::lowest();
  std::vector<Place> places_;
  SeqRing<Stored> ring_;                  // every live crumb in receipt order: decay pops the front
  std::deque<OwnCreated> own_created_;    // t_created of this robot's own live crumbs, in ring order
  std::vector<Cell> cells_;               // a cell's index stays while it lives; free ones are reused
  std::vector<std::uint32_t> free_cells_;
  std::size_t sweep_at_ = 0;              // sweep_cells()' place in cells_
  FlatIndex index_;                       // the cells in use (empty ones until swept), by CellKeyHash of their keys
  std::vector<std::vector<std::uint32_t>> cells_of_event_;          // the cells in use, by Event
};

template <class F>
void Trail::for_each_crumb(F&& f) const {
  for (const Crumb& c : crumbs_in_order()) f(c);
}

template <class F>
void Trail::move_all(F&& where) {
  std::vector<Crumb> all = crumbs_in_order();
  ring_.clear();
  own_created_.clear();
  cells_.clear();
  free_cells_.clear();
  sweep_at_ = 0;
  index_.clear();
  cells_of_event_.clear();
  last_received_ = std::numeric_limits<float>::lowest();   // re-added in the same receipt order
  for (Crumb& c : all) {
    c.location = where(c);
    add_crumb(c);
  }
}

}  // namespace lost::core
