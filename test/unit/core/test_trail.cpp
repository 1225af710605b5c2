#include <gtest/gtest.h>

#include <deque>
#include <memory>
#include <numbers>
#include <random>

#include "lost/core/trail.hpp"
#include "lost/core/transform.hpp"

using namespace lost::core;

namespace {
constexpr EventId A = 0, B = 1;
Crumb crumb(EventId e, Vec2 at, double d, double t_received = 0.0) { return Crumb{e, at, d, t_received, t_received}; }
}  // namespace

TEST(TrailPlaces, OnePlacePerEventReplaceRule) {
  Trail trail(1.5, 240.0, 1000);
  trail.experience(A, {0.0, 0.0}, 0.0);
  trail.experience(B, {10.0, 5.0}, 10.0);
  trail.experience(A, {0.3, -0.1}, 20.0);   // II-A.4: replaces, never duplicates
  ASSERT_EQ(trail.places().size(), 2u);
  EXPECT_EQ(trail.place(A)->location, Vec2(0.3, -0.1));
  EXPECT_DOUBLE_EQ(trail.place(A)->stamp, 20.0);
  EXPECT_EQ(trail.place(B)->location, Vec2(10.0, 5.0));
}

TEST(TrailMoveAll, MovesCrumbsKeepsPlacesAndDecayOrder) {
  Trail trail(1.5, 240.0, 1000);
  trail.experience(A, {0.0, 0.0}, 0.0);
  trail.add_crumb(crumb(A, {1.0, 0.0}, 5.0, 10.0));
  trail.add_crumb(crumb(B, {0.0, 2.0}, 6.0, 20.0));
  const Similarity2 quarter{1.0, std::numbers::pi / 2, Vec2{3.0, 0.0}};
  trail.move_all([map = quarter.linear()](const Crumb& c) { return map(c.location); });
  EXPECT_EQ(trail.place(A)->location, Vec2(0.0, 0.0));   // anchors stay
  auto hint = trail.best_crumb_near(A, {3.0, 1.0}, 0.1);
  ASSERT_TRUE(hint);   // (1, 0) rotated a quarter turn and shifted: (3, 1)
  EXPECT_NEAR(hint->target.x(), 3.0, 1e-12);
  EXPECT_NEAR(hint->target.y(), 1.0, 1e-12);
  EXPECT_EQ(trail.decay(250.5), 1u);   // still the older one first
  EXPECT_TRUE(trail.best_crumb_near(B, {1.0, 0.0}, 0.1));
}

TEST(TrailDecay, CrumbExactlyAtAgeSurvivesAndIsGoneJustAfter) {
  Trail trail(1.5, 240.0, 1000);
  trail.add_crumb(crumb(A, {0.0, 0.0}, 1.0, 100.0));
  trail.add_crumb(crumb(A, {1.0, 0.0}, 2.0, 150.0));
  EXPECT_EQ(trail.decay(340.0), 0u);       // age exactly a = 240 s: not older than a
  EXPECT_EQ(trail.crumb_count(), 2u);
  EXPECT_EQ(trail.decay(340.0 + 1e-9), 1u);
  EXPECT_EQ(trail.crumb_count(), 1u);
  EXPECT_EQ(trail.decay(390.5), 1u);
  EXPECT_EQ(trail.crumb_count(), 0u);
  EXPECT_FALSE(trail.best_crumb_near(A, {0.0, 0.0}, 5.0));
}

TEST(TrailDecay, AgeCountsFromReceiptNotFromTheCreatorsClock) {
  // The creator's clock is 10,000 s ahead; only the receipt time matters.
  Trail trail(1.5, 240.0, 1000);
  trail.add_crumb(Crumb{A, {0.0, 0.0}, 3.0, /*t_created=*/10'050.0, /*t_received=*/50.0});
  EXPECT_EQ(trail.decay(289.0), 0u);
  EXPECT_EQ(trail.decay(291.0), 1u);
}

TEST(TrailReading, Figure2SteersToLowestDistanceNotNearest) {
  // Figure 2: several crumbs within r; the robot goes to the one with d = 7.
  Trail trail(1.5, 240.0, 1000);
  const Vec2 robot{0.0, 0.0};
  trail.add_crumb(crumb(A, {0.2, 0.1}, 11.0));    // nearest, but higher d
  trail.add_crumb(crumb(A, {-1.0, 0.5}, 9.0));
  trail.add_crumb(crumb(A, {1.0, 1.0}, 7.0));     // the lowest d within r
  trail.add_crumb(crumb(A, {3.0, 0.0}, 2.0));     // lower d, but outside r
  trail.add_crumb(crumb(B, {0.5, 0.0}, 1.0));     // another Event
  auto hint = trail.best_crumb_near(A, robot, 1.5);
  ASSERT_TRUE(hint);
  EXPECT_DOUBLE_EQ(hint->d, 7.0);
  EXPECT_NEAR(hint->heading, std::atan2(1.0, 1.0), 1e-12);
  EXPECT_NEAR(hint->distance, std::sqrt(2.0), 1e-12);
}

TEST(TrailNewestNear, CanLeaveOutTheRobotsOwnCrumbs) {
  Trail trail(1.5, 240.0, 1000);
  trail.add_crumb(crumb(A, {0.5, 0.0}, 5.0, 10.0));    // a team-mate's
  Crumb own = crumb(B, {0.0, 0.5}, 3.0, 30.0);          // this robot's, newer
  own.own = true;
  trail.add_crumb(own);
  trail.add_crumb(crumb(A, {4.0, 0.0}, 1.0, 40.0));    // a team-mate's, out of reach
  EXPECT_EQ(trail.newest_near({0.0, 0.0}, 1.0, 2), 30.0);
  EXPECT_EQ(trail.newest_near({0.0, 0.0}, 1.0, 2, true), 10.0);
  EXPECT_FALSE(trail.newest_near({0.0, 3.0}, 1.0, 2, true));
}

// newest_near() stops early in a cell once nothing in it can be newer than
// the answer so far; the answer must stay a full scan's.
TEST(TrailNewestNear, IsTheNewestInReachAsAScanFindsIt) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(-8.0, 8.0);
  Trail trail(1.5, 240.0, 100'000);
  for (int i = 0; i < 4000; ++i) {
    Crumb c = crumb(static_cast<EventId>(i % 3 == 0), {coord(rng), coord(rng)}, 1.0, 0.05 * i);
    c.own = i % 4 == 0;
    trail.add_crumb(c);
  }
  trail.decay(240.0 + 50.0);
  for (int q = 0; q < 300; ++q) {
    const Vec2 at{coord(rng), coord(rng)};
    const double radius = q % 2 == 0 ? 1.5 : 0.4;
    for (const bool mates_only : {false, true}) {
      std::optional<double> scan;
      trail.for_each_crumb([&](const Crumb& c) {
        if ((mates_only && c.own) || (c.location - at).norm() > radius) return;
        if (!scan || c.t_received > *scan) scan = c.t_received;
      });
      EXPECT_EQ(trail.newest_near(at, radius, 2, mates_only), scan) << "query " << q;
    }
  }
}

TEST(TrailNearestCrumb, IsTheClosestOfItsEventAtAnyDistanceAsAScanFindsIt) {
  Trail trail(1.5, 240.0, 100'000);
  EXPECT_FALSE(trail.nearest_crumb(A, {0.0, 0.0}));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-60.0, 60.0);
  for (int i = 0; i < 3000; ++i)
    trail.add_crumb(crumb(i % 3 == 0 ? B : A, {coord(rng), coord(rng)}, 1.0, static_cast<double>(i) * 0.1));
  trail.decay(270.0);   // the oldest tenth (received before 30 s) is gone and must not be found
  for (int q = 0; q < 200; ++q) {
    const Vec2 at{coord(rng) * 1.5, coord(rng) * 1.5};   // some queries lie outside the crumbs' square
    for (const EventId e : {A, B}) {
      std::optional<Vec2> scan;
      trail.for_each_crumb([&](const Crumb& c) {
        if (c.event == e && (!scan || (c.location - at).squaredNorm() < (*scan - at).squaredNorm())) scan = c.location;
      });
      const auto found = trail.nearest_crumb(e, at);
      ASSERT_TRUE(found && scan);
      EXPECT_EQ(*found, *scan) << "query (" << at.x() << ", " << at.y() << "), event " << e;
    }
  }
  EXPECT_FALSE(trail.nearest_crumb(2, {0.0, 0.0}));   // an Event with no crumbs

  // A bounded trail that keeps dropping its oldest crumbs, cells and all.
  Trail bounded(1.5, 1e9, 300);
  for (int i = 0; i < 5000; ++i) {
    bounded.add_crumb(crumb(i % 7 == 0 ? B : A, {coord(rng) * 0.2, coord(rng) * 0.2}, 1.0, static_cast<double>(i)));
    if (i % 97 != 0) continue;
    const Vec2 at{coord(rng) * 0.3, coord(rng) * 0.3};
    for (const EventId e : {A, B}) {
      std::optional<Vec2> scan;
      bounded.for_each_crumb([&](const Crumb& c) {
        if (c.event == e && (!scan || (c.location - at).squaredNorm() < (*scan - at).squaredNorm())) scan = c.location;
      });
      EXPECT_EQ(bounded.nearest_crumb(e, at), scan) << "after " << i + 1 << " crumbs, event " << e;
    }
  }

  // A sparse trail: two crumbs 500 m apart, asked from near one and from far from both.
  Trail sparse(1.5, 240.0, 10);
  sparse.add_crumb(crumb(A, {0.0, 0.0}, 1.0));
  sparse.add_crumb(crumb(A, {500.0, 0.0}, 1.0));
  sparse.add_crumb(crumb(B, {1.0, 0.0}, 1.0));
  EXPECT_EQ(sparse.nearest_crumb(A, {2.0, 1.0}), Vec2(0.0, 0.0));
  EXPECT_EQ(sparse.nearest_crumb(A, {260.0, 300.0}), Vec2(500.0, 0.0));
  EXPECT_EQ(sparse.nearest_crumb(B, {499.0, 0.0}), Vec2(1.0, 0.0));
}

TEST(TrailReading, NoCrumbWithinRadiusIsNoInformation) {
  Trail trail(1.5, 240.0, 1000);
  trail.add_crumb(crumb(A, {5.0, 5.0}, 1.0));
  EXPECT_FALSE(trail.best_crumb_near(A, {0.0, 0.0}, 1.5));   // the paper's d_T = -1
}

TEST(TrailReading, TiesBreakByDistanceThenAge) {
  Trail trail(1.5, 240.0, 1000);
  trail.add_crumb(crumb(A, {1.0, 0.0}, 5.0, 1.0));
  trail.add_crumb(crumb(A, {0.5, 0.0}, 5.0, 2.0));
  trail.add_crumb(crumb(A, {0.0, 0.5}, 5.0, 3.0));   // same d, same distance, newer
  auto hint = trail.best_crumb_near(A, {0.0, 0.0}, 1.5);
  ASSERT_TRUE(hint);
  EXPECT_EQ(hint->target, Vec2(0.5, 0.0));
}

// A cell lists its crumbs newest first; two crumbs alike in all the reading
// compares (a trail heard twice) must still give the linear scan's answer.
TEST(TrailReading, AnExactTieGoesToTheOlderCrumbAsInTheLinearScan) {
  Trail trail(1.5, 240.0, 1000);
  for (std::uint16_t sender : {3, 4, 5}) {
    Crumb c = crumb(A, {0.5, 0.0}, 5.0, 2.0);
    c.sender = sender;
    trail.add_crumb(c);
  }
  const auto fast = trail.best_crumb_near(A, {0.0, 0.0}, 1.5);
  const auto slow = trail.best_crumb_near_linear(A, {0.0, 0.0}, 1.5);
  ASSERT_TRUE(fast && slow);
  EXPECT_EQ(fast->sender, 3);
  EXPECT_EQ(slow->sender, 3);
}

TEST(TrailReading, IndexAgreesWithLinearScanOnRandomTrails) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(-30.0, 30.0), d(0.0, 50.0);
  Trail trail(1.5, 240.0, 100'000);
  for (int i = 0; i < 20'000; ++i)
    trail.add_crumb(crumb(static_cast<EventId>(i % 2), {pos(rng), pos(rng)}, std::round(d(rng)), i * 0.01));
  trail.decay(240.0 + 50.0);   // drop the oldest quarter: cells lose their oldest crumbs, some empty
  for (int q = 0; q < 2000; ++q) {
    const Vec2 at{pos(rng), pos(rng)};
    const double r = q % 3 == 0 ? 4.0 : 1.5;   // radii beyond the cell size too
    const auto fast = trail.best_crumb_near(A, at, r);
    const auto slow = trail.best_crumb_near_linear(A, at, r);
    ASSERT_EQ(fast.has_value(), slow.has_value());
    if (fast) {
      EXPECT_EQ(fast->target, slow->target);
      EXPECT_EQ(fast->d, slow->d);
    }
  }
}

TEST(TrailCapacity, OldestCrumbsGoFirstWhenFull) {
  Trail trail(1.5, 240.0, 3);
  for (int i = 0; i < 5; ++i) trail.add_crumb(crumb(A, {static_cast<double>(i), 0.0}, i, i));
  EXPECT_EQ(trail.crumb_count(), 3u);
  std::vector<double> ds;
  trail.for_each_crumb([&](const Crumb& c) { ds.push_back(c.d); });
  EXPECT_EQ(ds, (std::vector<double>{2.0, 3.0, 4.0}));
}

TEST(TrailDescend, FollowsFallingDistanceAndStopsWhereItNoLongerFalls) {
  Trail trail(1.5, 240.0, 1000);
  // A trail to A along the x axis, d falling eastward; a crumb of B on the way is not A's.
  for (int i = 0; i <= 10; ++i) trail.add_crumb(crumb(A, {1.0 * i, 0.0}, 100.0 - 8.0 * i));
  trail.add_crumb(crumb(B, {3.0, 0.5}, 1.0));
  trail.add_crumb(crumb(A, {10.5, 3.0}, 90.0));   // beyond the end, d rises again: not followed
  std::vector<Hint> path;
  trail.descend(A, {0.2, 0.0}, 1.5, 100, path);
  ASSERT_GE(path.size(), 5u);
  for (std::size_t k = 1; k < path.size(); ++k) {
    EXPECT_GT(path[k].target.x(), path[k - 1].target.x());   // onward, never back
    EXPECT_LT(path[k].d, path[k - 1].d);
    EXPECT_NEAR(path[k].distance, (path[k].target - path[k - 1].target).norm(), 1e-12);
  }
  EXPECT_EQ(path.back().target, Vec2(10.0, 0.0));
  trail.descend(A, {0.2, 0.0}, 1.5, 3, path);
  EXPECT_EQ(path.size(), 3u);   // bounded
  trail.descend(A, {0.2, 0.0}, 1.5, 100, path, 3.0);
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.back().target, Vec2(4.0, 0.0)) << "ends with the first crumb beyond 3 m of where it began";
  trail.descend(A, {0.0, 20.0}, 1.5, 100, path);
  EXPECT_TRUE(path.empty());   // nothing within reach
}

// The FIFO points into the trail's own cells: a copy must stand on its own
// once the original changes or is gone.
TEST(Trail, ACopyHoldsItsOwnCrumbs) {
  auto original = std::make_unique<Trail>(1.5, 100.0, 1000);
  for (int i = 0; i < 50; ++i) original->add_crumb(crumb(A, {0.5 * i, 0.0}, 50.0 - i, 1.0 * i));
  Trail copy = *original;
  Trail assigned(1.0, 1.0, 1);
  assigned = copy;
  original->decay(1000.0);   // every crumb of the original goes
  EXPECT_EQ(original->crumb_count(), 0u);
  original.reset();
  for (const Trail* t : {&copy, &assigned}) {
    EXPECT_EQ(t->crumb_count(), 50u);
    const auto hint = t->best_crumb_near(A, {24.5, 0.0}, 1.0);
    ASSERT_TRUE(hint);
    EXPECT_DOUBLE_EQ(hint->d, 1.0);   // the crumb at 24.5 m, d = 50 - 49
  }
  EXPECT_EQ(copy.decay(120.0), 20u);   // received at 0..19 s: older than 100 s at 120 s
  const Trail moved = std::move(copy);
  EXPECT_EQ(moved.crumb_count(), 30u);
}

// A Trail keeps 16 bytes a crumb: a team-mate's creation time (its own clock)
// goes, this robot's own stays (its path says where the crumb was dropped);
// a location is kept to half a step of cell_m / 65535.
TEST(Trail, KeepsTheCreationTimeOfItsOwnCrumbsOnly) {
  Trail trail(1.5, 1000.0, 1000);
  for (int i = 0; i < 600; ++i) {   // over two of the store's blocks
    Crumb c{A, {0.01 * i, -3.0 + 0.002 * i}, 1.0 * i, 5000.0 + i, 1.0 * i};
    c.own = i % 3 == 0;
    c.sender = c.own ? 0 : 7;
    trail.add_crumb(c);
  }
  trail.decay(1000.0 + 100.5);   // the first 101 go
  int seen = 0, i = 101;
  trail.for_each_crumb([&](const Crumb& c) {
    EXPECT_EQ(c.own, i % 3 == 0);
    EXPECT_DOUBLE_EQ(c.t_created, c.own ? 5000.0 + i : 0.0);
    EXPECT_EQ(c.sender, c.own ? 0 : 7);
    EXPECT_NEAR(c.location.x(), 0.01 * i, 0.5 * trail.location_step() + 1e-12);
    EXPECT_NEAR(c.location.y(), -3.0 + 0.002 * i, 0.5 * trail.location_step() + 1e-12);
    EXPECT_DOUBLE_EQ(c.t_received, 1.0 * i);
    ++seen;
    ++i;
  });
  EXPECT_EQ(seen, 499);
  EXPECT_NEAR(trail.location_step(), 1.5 / 65535, 1e-15);   // 23 micrometres
}

// The Trail keeps a crumb's sender in a byte: one past it comes back
// unknown, never as another robot.
TEST(Trail, KeepsSendersUpToItsByteAndTheRestUnknown) {
  Trail trail(1.5, 1000.0, 1000);
  const std::vector<std::uint16_t> sent{0, 1, Trail::kMaxStoredSender, Trail::kMaxStoredSender + 1, 1000,
                                        Trail::kUnknownSender};
  for (std::size_t i = 0; i < sent.size(); ++i)
    trail.add_crumb(Crumb{A, {0.3 * static_cast<double>(i), 0.0}, 1.0, 0.0, 1.0, false, sent[i]});
  std::vector<std::uint16_t> kept;
  trail.for_each_crumb([&](const Crumb& c) { kept.push_back(c.sender); });
  EXPECT_EQ(kept, (std::vector<std::uint16_t>{0, 1, Trail::kMaxStoredSender, Trail::kUnknownSender,
                                              Trail::kUnknownSender, Trail::kUnknownSender}));
  const auto hint = trail.best_crumb_near(A, {0.3 * 2, 0.0}, 0.1);
  ASSERT_TRUE(hint);
  EXPECT_EQ(hint->sender, Trail::kMaxStoredSender);
}

// max_crumbs above what a cell's index can number is held to kMaxCrumbs.
TEST(Trail, HoldsItsBoundToWhatItsCellIndexCanNumber) {
  Trail trail(1.5, 1000.0, std::size_t{1} << 30);
  for (int i = 0; i < 10; ++i) trail.add_crumb(Crumb{A, {1.0 * i, 0.0}, 1.0, 0.0, 1.0 * i});
  EXPECT_EQ(trail.crumb_count(), 10u);
  EXPECT_EQ(trail.max_crumbs(), Trail::kMaxCrumbs);
}

// A crumb is found only through its cell's list; cells empty as their crumbs
// decay and fill again. Every live crumb must still come back, in receipt
// order, and emptied cells must be let go.
TEST(Trail, KeepsEveryLiveCrumbWhileItsCellsEmptyAndFillAgain) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-2.0, 2.0);
  for (const std::size_t bound : {std::size_t{100'000}, std::size_t{150}}) {
    Trail trail(1.5, 20.0, bound);
    std::deque<Crumb> expected;
    std::size_t most_cells = 0;
    for (int i = 0; i < 6000; ++i) {
      // Out along x and back: cells are left, emptied, and filled again.
      const double t = 0.05 * i, x = 40.0 - std::abs(40.0 - 0.3 * t);
      Crumb c{static_cast<EventId>(i % 3 == 0), {x + jitter(rng), jitter(rng)}, 1.0 * (i % 17), 0.0, t,
              i % 5 == 0, static_cast<std::uint16_t>(i % 9)};
      if (c.own) c.t_created = 1000.0 + t;
      trail.add_crumb(c);
      expected.push_back(c);
      while (expected.size() > bound) expected.pop_front();
      trail.decay(t);
      while (!expected.empty() && t - expected.front().t_received > 20.0) expected.pop_front();
      most_cells = std::max(most_cells, trail.cell_count());
      if (i % 250 != 0) continue;
      ASSERT_EQ(trail.crumb_count(), expected.size()) << "after " << i + 1;
      std::size_t k = 0;
      trail.for_each_crumb([&](const Crumb& got) {
        const Crumb& want = expected[k++];
        EXPECT_EQ(got.event, want.event);
        EXPECT_EQ(got.own, want.own);
        EXPECT_EQ(got.sender, want.sender);
        EXPECT_DOUBLE_EQ(got.d, want.d);
        EXPECT_DOUBLE_EQ(got.t_received, static_cast<float>(want.t_received));
        EXPECT_DOUBLE_EQ(got.t_created, want.own ? want.t_created : 0.0);
        EXPECT_NEAR((got.location - want.location).norm(), 0.0, trail.location_step());
      });
      EXPECT_EQ(k, expected.size());
    }
    // 20 s of crumbs span 6 m of x and 4 m of y: at most 6 x 4 cells of 1.5 m
    // per Event are live at once, against the 2 x 27 x 4 the run passes.
    EXPECT_LE(most_cells, 2u * 2u * 6u * 4u) << "bound " << bound;
  }
}

// Locations beyond the cells' 32 bits are kept in the edge cells, not wrapped.
TEST(Trail, KeepsCrumbsFarOutInItsEdgeCells) {
  Trail trail(1.5, 1000.0, 1000);
  trail.add_crumb(Crumb{A, {1e12, -1e12}, 1.0, 0.0, 1.0});
  trail.add_crumb(Crumb{A, {0.5, 0.0}, 2.0, 0.0, 2.0});
  EXPECT_EQ(trail.crumb_count(), 2u);
  const auto hint = trail.best_crumb_near(A, {0.0, 0.0}, 5.0);
  ASSERT_TRUE(hint);
  EXPECT_DOUBLE_EQ(hint->d, 2.0);   // the far one is not wrapped round into reach
  EXPECT_FALSE(trail.best_crumb_near(A, {1e12, -1e12}, 5.0));   // nor found where it is: 3e9 m is the edge
  EXPECT_EQ(trail.nearest_crumb(A, {0.0, 0.0}), Vec2(0.5, 0.0));
}
