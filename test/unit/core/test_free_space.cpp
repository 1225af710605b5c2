#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "lost/core/free_space.hpp"
#include "lost/core/geometry.hpp"

using namespace lost::core;

namespace {
// The controller's fan: -80 to 80 degrees, 5 apart.
struct Fan {
  std::vector<double> bearings;
  CorridorFan fan;
  static std::vector<double> make() {
    std::vector<double> b;
    for (double a = -deg_to_rad(80.0); a <= deg_to_rad(80.0) + 1e-9; a += deg_to_rad(5.0)) b.push_back(a);
    return b;
  }
  Fan() : bearings(make()), fan(bearings, deg_to_rad(5.0)) {}
  FanPoints at(const std::vector<std::pair<double, double>>& range_bearing) const {
    FanPoints p;
    for (const auto& [r, a] : range_bearing) p.push_back(r * std::cos(a), r * std::sin(a), fan.steps_from_first(a));
    return p;
  }
  std::vector<double> free(const FanPoints& p, CorridorFan::Lanes lanes, double w = 0.35, double exact_within = 3.0) {
    std::vector<double> out(bearings.size());
    fan.free_distances(p, w, exact_within, 8.0, out, lanes);
    return out;
  }
};
}  // namespace

// One point dead ahead: the straight corridor meets it at its range less the
// half chord (all of w); a corridor 5 degrees off still meets it, later; one
// whose centre line passes more than w from it is free up to the cap.
TEST(CorridorFan, AFreeDistanceIsWhereTheCorridorFirstMeetsAPoint) {
  Fan f;
  const auto free = f.free(f.at({{2.0, 0.0}}), CorridorFan::Lanes::one);
  const std::size_t ahead = 16;   // the 0-degree direction
  ASSERT_NEAR(f.bearings[ahead], 0.0, 1e-12);
  EXPECT_NEAR(free[ahead], 2.0 - 0.35, 1e-12);
  const double lat = 2.0 * std::sin(deg_to_rad(5.0));
  EXPECT_NEAR(free[ahead + 1], 2.0 * std::cos(deg_to_rad(5.0)) - std::sqrt(0.35 * 0.35 - lat * lat), 1e-12);
  EXPECT_DOUBLE_EQ(free[ahead + 3], 8.0);   // 2 sin 15 deg = 0.52 m off: missed
  EXPECT_DOUBLE_EQ(free[0], 8.0);
}

// A point behind the fan's edge or beyond exact_within + w changes nothing.
TEST(CorridorFan, PointsBehindOrFarLeaveTheCorridorsFree) {
  Fan f;
  for (const auto& free : {f.free(f.at({{1.0, deg_to_rad(170.0)}}), CorridorFan::Lanes::two),
                           f.free(f.at({{3.4, 0.0}}), CorridorFan::Lanes::two)})
    for (double d : free) EXPECT_DOUBLE_EQ(d, 8.0);
}

// Four and two at a time and one at a time give the same distances to the
// bit, on scans of every kind: near clutter, far walls, points on the fan's edges.
TEST(CorridorFan, FourAndTwoLanesGiveTheSameDistancesAsOne) {
  Fan f;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> range(0.05, 4.0), bearing(-deg_to_rad(90.0), deg_to_rad(90.0));
  for (int scan = 0; scan < 200; ++scan) {
    std::vector<std::pair<double, double>> beams;
    for (int i = 0; i < 180; ++i) beams.emplace_back(range(rng), i % 60 == 0 ? f.bearings[i / 60 * 16] : bearing(rng));
    const FanPoints p = f.at(beams);
    const double w = 0.2 + 0.05 * (scan % 6);
    const auto one = f.free(p, CorridorFan::Lanes::one, w);
    const auto two = f.free(p, CorridorFan::Lanes::two, w);
    const auto four = f.free(p, CorridorFan::Lanes::four, w);
    ASSERT_EQ(one.size(), two.size());
    ASSERT_EQ(one.size(), four.size());
    for (std::size_t k = 0; k < one.size(); ++k) {
      ASSERT_EQ(one[k], two[k]) << "scan " << scan << ", direction " << k;
      ASSERT_EQ(one[k], four[k]) << "scan " << scan << ", direction " << k << " (four lanes)";
    }
  }
}
