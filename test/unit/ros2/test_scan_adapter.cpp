#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "lost/ros2/scan_adapter.hpp"

using namespace lost;
constexpr double kPi = std::numbers::pi;
constexpr float kInf = std::numeric_limits<float>::infinity();

namespace {
double deg(double d) { return d * kPi / 180.0; }
// The output beam nearest `bearing`.
float beam_at(const drivers::LaserScan& s, double bearing) {
  return s.ranges[static_cast<std::size_t>(std::lround((bearing - s.angle_min) / s.angle_increment))];
}
// A laser of `beams` over `fov` starting at `angle_min`, seeing a wall at 2 m
// everywhere except an object at 1 m around bearing `object` (+-5 degrees).
struct Laser {
  std::vector<float> ranges;
  ros2::RawScan raw;
  Laser(double angle_min, double fov, int beams, double object, bool ends_included = true) {
    const double inc = fov / (ends_included ? beams - 1 : beams);
    for (int i = 0; i < beams; ++i) {
      const double a = std::remainder(angle_min + i * inc, 2 * kPi);
      ranges.push_back(std::abs(std::remainder(a - object, 2 * kPi)) < deg(5.0) ? 1.0f : 2.0f);
    }
    raw = ros2::RawScan{angle_min, inc, 0.1, 12.0, ranges};
  }
};
}  // namespace

TEST(ScanAdapter, EveryLayoutLandsOnTheControllersHalfDegreeBeams) {
  struct Case {
    const char* name;
    double angle_min, fov;
    int beams;
    bool ends;
  };
  for (const Case c : {Case{"SICK 180/361", -kPi / 2, kPi, 361, true}, Case{"Hokuyo 270/720", deg(-135), deg(270), 720, false},
                       Case{"TurtleBot 3 LDS 360/360 from 0", 0.0, 2 * kPi, 360, false},
                       Case{"360/360 from -pi", -kPi, 2 * kPi, 360, false}}) {
    for (double object : {deg(-60), deg(0), deg(30), deg(85)}) {
      Laser laser(c.angle_min, c.fov, c.beams, object, c.ends);
      drivers::LaserScan out;
      ros2::ScanAdaptation stats;
      ASSERT_FALSE(ros2::adapt_scan(laser.raw, out, &stats)) << c.name;
      ASSERT_EQ(out.ranges.size(), 361u);
      EXPECT_NEAR(out.angle_min, -kPi / 2, 1e-12);
      EXPECT_NEAR(out.angle_increment, kPi / 360, 1e-12);
      EXPECT_EQ(out.range_max, 8.0);
      EXPECT_EQ(stats.unseen, 0u) << c.name;
      EXPECT_EQ(beam_at(out, object), 1.0f) << c.name << " object at " << object;
      for (double side : {object + deg(20), object - deg(20)})
        if (std::abs(side) <= kPi / 2) {
          EXPECT_EQ(beam_at(out, side), 2.0f) << c.name;
        }
    }
  }
}

TEST(ScanAdapter, AnUpsideDownLaserIsMirroredBack) {
  // Negative increment: beam i at +90 - i/2 degrees. An object on the left must stay on the left.
  std::vector<float> ranges(361, 2.0f);
  ranges[20] = 1.0f;   // +80 degrees
  drivers::LaserScan out;
  ASSERT_FALSE(ros2::adapt_scan(ros2::RawScan{kPi / 2, -kPi / 360, 0.1, 10.0, ranges}, out));
  EXPECT_EQ(beam_at(out, deg(80)), 1.0f);
  EXPECT_EQ(beam_at(out, deg(-80)), 2.0f);
}

TEST(ScanAdapter, RangesFollowRep117) {
  std::vector<float> ranges(361, 2.0f);
  ranges[180] = kInf;                                        // nothing hit
  ranges[100] = -kInf;                                       // too close
  ranges[101] = std::numeric_limits<float>::quiet_NaN();     // no measurement
  ranges[260] = 0.0f;                                        // LDS: no measurement
  ranges[261] = 0.05f;                                       // below range_min
  ranges[300] = 11.0f;                                       // beyond the 8 m the controller knows
  drivers::LaserScan out;
  ros2::ScanAdaptation stats;
  ASSERT_FALSE(ros2::adapt_scan(ros2::RawScan{-kPi / 2, kPi / 360, 0.12, 30.0, ranges}, out, &stats));
  EXPECT_EQ(out.ranges[180], 8.0f);
  EXPECT_NEAR(out.ranges[100], 0.12f, 1e-6);
  EXPECT_EQ(out.ranges[300], 8.0f);
  EXPECT_EQ(stats.ignored, 3u);
  EXPECT_EQ(stats.unseen, 3u);   // the ignored beams, with nothing else over them
  EXPECT_EQ(out.ranges[101], 8.0f);
  for (float r : out.ranges) EXPECT_TRUE(std::isfinite(r));
}

// Found by fuzz_ros2_msgs: a range_min beyond the cap made a "too close" beam
// read farther than the controller's range.
TEST(ScanAdapter, ATooCloseBeamStaysWithinTheCapWhateverRangeMinSays) {
  std::vector<float> ranges(361, 2.0f);
  ranges[100] = -kInf;
  drivers::LaserScan out;
  ASSERT_FALSE(ros2::adapt_scan(ros2::RawScan{-kPi / 2, kPi / 360, 50.0, 100.0, ranges}, out));
  EXPECT_EQ(out.ranges[100], static_cast<float>(ros2::kRangeCap));
}

TEST(ScanAdapter, ACoarseLaserFillsEveryBeamWithTheNearestObstacle) {
  // 36 beams 10 degrees apart, from -180: each covers 20 half-degree beams.
  std::vector<float> ranges(36, 3.0f);
  ranges[18] = 0.6f;   // straight ahead
  drivers::LaserScan out;
  ros2::ScanAdaptation stats;
  ASSERT_FALSE(ros2::adapt_scan(ros2::RawScan{-kPi, deg(10), 0.1, 10.0, ranges}, out, &stats));
  EXPECT_EQ(stats.unseen, 0u);
  EXPECT_EQ(beam_at(out, 0.0), 0.6f);
  EXPECT_EQ(beam_at(out, deg(4.5)), 0.6f);
  EXPECT_EQ(beam_at(out, deg(30)), 3.0f);
}

TEST(ScanAdapter, ANarrowLaserLeavesItsSidesUnseenAndCounted) {
  std::vector<float> ranges(241, 2.0f);   // 120 degrees
  drivers::LaserScan out;
  ros2::ScanAdaptation stats;
  ASSERT_FALSE(ros2::adapt_scan(ros2::RawScan{deg(-60), kPi / 360, 0.1, 10.0, ranges}, out, &stats));
  EXPECT_EQ(stats.unseen, 361u - 241u);
  EXPECT_EQ(beam_at(out, deg(80)), 8.0f);
  EXPECT_EQ(beam_at(out, 0.0), 2.0f);
}

TEST(ScanAdapter, RefusesHeadersItCannotUseAndKeepsNothing) {
  std::vector<float> ranges(10, 1.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  drivers::LaserScan out;
  out.ranges = {5.0f};
  EXPECT_TRUE(ros2::adapt_scan(ros2::RawScan{0.0, 0.0, 0.1, 10.0, ranges}, out));
  EXPECT_TRUE(ros2::adapt_scan(ros2::RawScan{nan, 0.1, 0.1, 10.0, ranges}, out));
  EXPECT_TRUE(ros2::adapt_scan(ros2::RawScan{0.0, 0.1, 0.1, nan, ranges}, out));
  EXPECT_TRUE(ros2::adapt_scan(ros2::RawScan{0.0, 0.1, 11.0, 10.0, ranges}, out));
  EXPECT_TRUE(ros2::adapt_scan(ros2::RawScan{0.0, 0.1, 0.1, 10.0, {}}, out));
  EXPECT_TRUE(ros2::adapt_scan(ros2::RawScan{0.0, 1.0, 0.1, 10.0, ranges}, out));   // 9 rad of beams
  EXPECT_EQ(out.ranges, std::vector<float>{5.0f});
}
