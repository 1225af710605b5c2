#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "lost/sim/wall_edges.hpp"

using lost::core::Vec2;
using lost::sim::OccupancyMap;
using lost::sim::WallEdges;

namespace {
// A 30 m x 20 m floor as SLAM draws one: outer walls, rooms of random
// furniture blocks, and 1% of the cells lone noise pixels.
struct ClutteredFloor {
  static constexpr int kWidth = 600, kHeight = 400;
  static constexpr double kRes = 0.05;
  std::vector<std::uint8_t> cells = [] {
    std::vector<std::uint8_t> c(kWidth * kHeight, 0);
    std::mt19937 rng(17);
    auto set = [&](int x, int y) {
      if (x >= 0 && y >= 0 && x < kWidth && y < kHeight) c[static_cast<std::size_t>(y) * kWidth + x] = 1;
    };
    for (int x = 0; x < kWidth; ++x) for (int t = 0; t < 4; ++t) { set(x, t); set(x, kHeight - 1 - t); }
    for (int y = 0; y < kHeight; ++y) for (int t = 0; t < 4; ++t) { set(t, y); set(kWidth - 1 - t, y); }
    std::uniform_int_distribution<int> px(0, kWidth - 1), py(0, kHeight - 1), side(2, 40);
    for (int block = 0; block < 60; ++block) {
      const int x0 = px(rng), y0 = py(rng), w = side(rng), h = side(rng);
      for (int y = y0; y < y0 + h; ++y) for (int x = x0; x < x0 + w; ++x) set(x, y);
    }
    for (int n = 0; n < kWidth * kHeight / 100; ++n) set(px(rng), py(rng));
    return c;
  }();
  OccupancyMap map{kWidth, kHeight, kRes, Vec2{-3.0, 2.0}, cells};
  WallEdges walls{map};

  // The cell boundaries between free and wall, in metres; outside the map is wall.
  double boundary_length() const {
    int sides = 0;
    for (int y = 0; y <= kHeight; ++y)
      for (int x = 0; x <= kWidth; ++x) {
        if (x < kWidth && map.occupied(x, y - 1) != map.occupied(x, y)) ++sides;
        if (y < kHeight && map.occupied(x - 1, y) != map.occupied(x, y)) ++sides;
      }
    return sides * kRes;
  }
};

// One scan's beam directions, as World::scan makes them.
std::vector<Vec2> directions(double heading, double angle_min, double increment, int beams) {
  std::vector<Vec2> dirs(beams);
  for (int i = 0; i < beams; ++i) dirs[i] = Vec2{std::cos(heading + angle_min + i * increment),
                                                 std::sin(heading + angle_min + i * increment)};
  return dirs;
}
}  // namespace

TEST(WallEdges, EdgesCoverEveryWallBoundaryOnce) {
  ClutteredFloor floor;
  EXPECT_GT(floor.walls.edges(), 1000u);
  EXPECT_NEAR(floor.walls.length_m(), floor.boundary_length(), 1e-6);
}

TEST(WallEdges, SkippingBucketsGivesTheSameRangesToTheBit) {
  // A bucket is skipped only when none of its edges could lower a range:
  // against casting every edge of the map, not one float may differ, for a
  // half-circle laser and a full one, anywhere on the floor.
  ClutteredFloor floor;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-3.0, 27.0), y(2.0, 22.0), th(-4.0, 4.0);
  int scans = 0, hits = 0;
  for (const auto& [fov, beams] : {std::pair{std::numbers::pi, 361}, std::pair{2.0 * std::numbers::pi, 720}}) {
    const double increment = fov / (beams - 1), angle_min = -0.5 * fov;
    for (int n = 0; n < 300;) {
      const Vec2 origin{x(rng), y(rng)};
      if (floor.map.occupied_at(origin)) continue;
      ++n;
      const double heading = th(rng);
      const auto dirs = directions(heading, angle_min, increment, beams);
      std::vector<float> culled(beams, 8.0f), every(beams, 8.0f);
      floor.walls.cast(origin, heading, 8.0, angle_min, increment, beams, dirs.data(), culled.data());
      floor.walls.cast(origin, heading, 8.0, angle_min, increment, beams, dirs.data(), every.data(),
                       WallEdges::Culling::none);
      ASSERT_EQ(std::memcmp(culled.data(), every.data(), beams * sizeof(float)), 0)
          << "origin " << origin.transpose() << " heading " << heading << " fov " << fov;
      for (const float r : culled) hits += r < 8.0f;
      ++scans;
    }
  }
  EXPECT_EQ(scans, 600);
  EXPECT_GT(hits, scans * 100);   // the scans met walls: the comparison was not of empty floors
}
