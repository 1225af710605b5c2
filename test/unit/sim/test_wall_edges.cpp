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

TEST(WallEdges, RoomsApartGiveTheSameRangesToTheBit) {
  // A wall field with a checkerboard in it, whose free cells touch only at
  // corners: each is a room of its own, met by beams through those corners.
  // Casting only the edges of the origin's room must lose no nearer hit.
  constexpr int kW = 120, kH = 80;
  std::vector<std::uint8_t> cells(kW * kH, 0);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool border = x < 2 || y < 2 || x >= kW - 2 || y >= kH - 2;
      const bool board = x >= 40 && x < 80 && y >= 20 && y < 60 && (x + y) % 2 == 1;
      const bool pocket_wall = x >= 90 && x < 110 && y >= 30 && y < 50 && !(x >= 94 && x < 106 && y >= 34 && y < 46);
      if (border || board || pocket_wall) cells[static_cast<std::size_t>(y) * kW + x] = 1;
    }
  const OccupancyMap map{kW, kH, 0.05, Vec2{0.0, 0.0}, cells};
  const WallEdges walls{map};
  std::vector<Vec2> origins;
  for (int y = 21; y < 59; y += 7)
    for (int x = 41; x < 79; x += 5) origins.push_back(map.center_of(x, y));   // on the board, either colour
  origins.push_back(map.center_of(20, 40));    // the open floor beside it
  origins.push_back(map.center_of(100, 40));   // inside the sealed pocket
  origins.push_back(map.center_of(85, 25));    // between the board and the pocket
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> x(0.1, 5.9), y(0.1, 3.9);
  for (int n = 0; n < 100; ++n) origins.push_back({x(rng), y(rng)});
  int scans = 0;
  for (const Vec2& origin : origins)
    for (const double heading : {std::numbers::pi / 4, -3 * std::numbers::pi / 4, 0.3}) {
      constexpr int kBeams = 721;
      const double increment = 2.0 * std::numbers::pi / (kBeams - 1), angle_min = -std::numbers::pi;
      const auto dirs = directions(heading, angle_min, increment, kBeams);
      std::vector<float> culled(kBeams, 8.0f), every(kBeams, 8.0f);
      walls.cast(origin, heading, 8.0, angle_min, increment, kBeams, dirs.data(), culled.data());
      walls.cast(origin, heading, 8.0, angle_min, increment, kBeams, dirs.data(), every.data(), WallEdges::Culling::none);
      ASSERT_EQ(std::memcmp(culled.data(), every.data(), kBeams * sizeof(float)), 0)
          << "origin " << origin.transpose() << " heading " << heading;
      ++scans;
    }
  EXPECT_EQ(scans, 3 * static_cast<int>(origins.size()));
}

TEST(WallEdges, AFullCircleLaserInACellSeesItsFourWalls) {
  // An edge straddling the laser's back (+-180 degrees from its heading)
  // lowers the beams at both ends of the fan, not only those at one.
  std::vector<std::uint8_t> cells(9, 1);
  cells[4] = 0;   // the middle of three by three
  const OccupancyMap map{3, 3, 0.1, Vec2{0.0, 0.0}, cells};
  const WallEdges walls{map};
  constexpr int kBeams = 721;
  const double increment = 2.0 * std::numbers::pi / (kBeams - 1), angle_min = -std::numbers::pi;
  for (const double heading : {0.0, 0.3, 2.0, -2.9}) {
    const Vec2 origin{0.15, 0.13};
    const auto dirs = directions(heading, angle_min, increment, kBeams);
    std::vector<float> ranges(kBeams, 8.0f);
    walls.cast(origin, heading, 8.0, angle_min, increment, kBeams, dirs.data(), ranges.data());
    const double farthest = std::hypot(0.2 - origin.x(), 0.2 - origin.y());   // to the corner (0.2, 0.2)
    for (int i = 0; i < kBeams; ++i) ASSERT_LE(ranges[i], farthest + 1e-6) << "beam " << i << " heading " << heading;
  }
}
