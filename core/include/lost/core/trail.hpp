#pragma once
// II-A.1 to II-A.4, II-B and II-D: one robot's Trail, the Places and Crumbs it
// holds in its own localization space, their decay, and the reading query.
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "lost/core/events.hpp"
#include "lost/core/geometry.hpp"

namespace lost::core {

// [E, L]: where this robot believes Event E happens.
struct Place {
  EventId event = 0;
  Vec2 location{0.0, 0.0};
  double stamp = 0.0;         // robot time it was set
};

// [P, L, d, t]: at L, Place P was d away (seconds since its Event); created at t.
// A robot of a large team holds many thousands: the members are ordered so
// that the 16-byte-aligned location comes first and the small ones share the
// last 8 bytes (48 bytes, not 64); the constructor keeps the paper's order.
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
  // decay_s is a; max_crumbs bounds memory, the oldest crumbs going first.
  Trail(double cell_m, double decay_s, std::size_t max_crumbs);
  // The FIFO points into cells_: a copy is rebuilt crumb by crumb, in receipt
  // order; a move keeps the cells where they are.
  Trail(const Trail& other);
  Trail& operator=(const Trail& other);
  Trail(Trail&&) noexcept = default;
  Trail& operator=(Trail&&) noexcept = default;

  // --- Places (II-A.4: at most one Place per Event) ---
  // This robot experienced `e` at `at`: replaces any Place for `e`.
  void experience(EventId e, const Vec2& at, double now);
  const Place* place(EventId e) const;
  std::span<const Place> places() const { return places_; }   // sorted by Event

  // --- Crumbs ---
  // Adds a crumb already in this frame. `t_received` is forced monotone so the
  // decay order stays the insertion order.
  void add_crumb(Crumb c);
  // II-B: destroys every crumb whose age since receipt exceeds a. Returns how many.
  std::size_t decay(double now);
  std::size_t crumb_count() const { return fifo_.size(); }

  // II-D: among crumbs of Event `goal` within `radius` of `at`, the one with the
  // lowest d. Ties break by distance to `at`, then by age, then by position,
  // so the answer never depends on hash order.
  std::optional<Hint> best_crumb_near(EventId goal, const Vec2& at, double radius) const;
  // The same answer by a scan of every crumb: the reference the index is tested
  // and benchmarked against.
  std::optional<Hint> best_crumb_near_linear(EventId goal, const Vec2& at, double radius) const;

  // The trail toward `goal` as a robot at `from` would follow it: from the best
  // crumb within `radius`, the best within `radius` of that, while d falls,
  // up to `max_points`. For showing the trail (RViz); steering uses one hint.
  std::vector<Vec2> descend(EventId goal, const Vec2& from, double radius, std::size_t max_points) const;

  // The location of the crumb of Event `e` nearest `at`, at any distance (ties
  // break by age, then by position): where a trail to `e` comes closest.
  std::optional<Vec2> nearest_crumb(EventId e, const Vec2& at) const;

  // The newest receipt time among crumbs of any Event within `radius` of `at`;
  // with mates_only, among team-mates' crumbs alone (not this robot's own).
  std::optional<double> newest_near(const Vec2& at, double radius, std::size_t event_count,
                                    bool mates_only = false) const;

  // Moves every crumb through `t` (the Places stay: they are the anchors).
  // Receipt order, and so decay, is kept.
  void transform_all(const struct Similarity2& t);
  // Moves every crumb to `where(crumb)`, keeping receipt order.
  template <class F>
  void move_all(F&& where);

  // Visits every live crumb, oldest first.
  template <class F>
  void for_each_crumb(F&& f) const {
    for (const auto& entry : fifo_) f(entry.cell->at(entry.seq));
  }

 private:
  struct CellKey {
    std::int64_t ix, iy;
    EventId event;
    bool operator==(const CellKey&) const = default;
  };
  struct CellKeyHash {
    std::size_t operator()(const CellKey& k) const noexcept;
  };
  struct Cell {
    CellKey key;                // its own key: the FIFO reaches a cell without a lookup
    std::vector<Crumb> crumbs;
    std::size_t head = 0;       // crumbs before head have decayed
    std::size_t base = 0;       // how many crumbs compaction has erased from the front
    std::size_t slot = 0;       // its place in keys_of_event_
    const Crumb& at(std::size_t seq) const { return crumbs[seq - base]; }
  };
  struct FifoEntry {
    Cell* cell;                 // cells_ keeps its elements in place while they live
    std::size_t seq;            // the crumb's position in its cell counting every crumb ever added
  };

  CellKey key_of(EventId e, const Vec2& p) const;
  void pop_oldest();

  double cell_m_;
  double decay_s_;
  std::size_t max_crumbs_;
  double last_received_ = -1e300;
  std::vector<Place> places_;
  std::unordered_map<CellKey, Cell, CellKeyHash> cells_;
  std::unordered_map<EventId, std::vector<CellKey>> keys_of_event_;   // every cell of cells_, by Event
  std::deque<FifoEntry> fifo_;
};

template <class F>
void Trail::move_all(F&& where) {
  std::vector<Crumb> all;
  all.reserve(fifo_.size());
  for_each_crumb([&](const Crumb& c) { all.push_back(c); });
  cells_.clear();
  keys_of_event_.clear();
  fifo_.clear();
  last_received_ = -1e300;   // re-added in the same receipt order
  for (Crumb& c : all) {
    c.location = where(c);
    add_crumb(c);
  }
}

}  // namespace lost::core
