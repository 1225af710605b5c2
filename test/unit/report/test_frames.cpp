#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lost/report/frames.hpp"

using namespace lost::core;
using namespace lost::report;

namespace {
// Places of a robot whose frame is the reference's turned by `deg` and scaled by `scale`.
std::vector<NamedPlace> turned(double deg, double scale = 1.0) {
  const double a = deg * std::numbers::pi / 180.0;
  auto map = [&](Vec2 p) { return Vec2{scale * (std::cos(a) * p.x() - std::sin(a) * p.y()) + 3.0,
                                       scale * (std::sin(a) * p.x() + std::cos(a) * p.y()) - 1.0}; };
  return {{"home", map({0, 0})}, {"source", map({20, 5})}};
}
}  // namespace

TEST(Frames, RotationAndScaleAgainstTheReference) {
  const auto f = frame_against(turned(30.0, 1.05), turned(0.0), TrailLimits{});
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->rotation_deg, -30.0, 1e-9);
  EXPECT_NEAR(f->scale, 1.0 / 1.05, 1e-9);
  EXPECT_EQ(f->common_places, 2u);
  EXPECT_FALSE(frame_against({{"home", {0, 0}}}, turned(0.0), TrailLimits{}));   // one common Place
}

TEST(Frames, TrackerUnwrapsASteadyTurnAndSamplesByPeriod) {
  FrameTracker tracker(TrailLimits{}, "", 10.0);
  for (int minute = 0; minute <= 200; ++minute) {
    const double t = 60.0 * minute;
    tracker.observe("ref", t, turned(0.0));
    tracker.observe("fly", t, turned(-2.0 * minute));   // 2 deg/min, past half a turn
  }
  EXPECT_EQ(tracker.reference(), "ref");
  ASSERT_TRUE(tracker.current("fly"));
  EXPECT_NEAR(tracker.current("fly")->rotation_deg, 400.0, 1e-6);
  const auto series = tracker.series();
  ASSERT_EQ(tracker.robots(), (std::vector<std::string>{"fly", "ref"}));
  ASSERT_EQ(series[0].size(), 201u);
  for (std::size_t i = 0; i < series[0].size(); ++i) EXPECT_NEAR(series[0][i].rotation_deg, 2.0 * i, 1e-6);
}

// A status stream whose clock runs far ahead (hostile, or a very long run)
// cannot grow a series without bound: it thins, and still spans the run.
TEST(Frames, ASeriesStaysBoundedAndSpansTheWholeRun) {
  FrameTracker tracker(TrailLimits{}, "ref", 10.0);
  tracker.observe("ref", 0.0, turned(0.0));
  const int n = 100000;
  for (int i = 0; i < n; ++i) tracker.observe("fly", 10.0 * i, turned(1e-3 * i));
  const auto fly = tracker.series()[0];
  EXPECT_LE(fly.size(), FrameTracker::kMaxSamples);
  EXPECT_GE(fly.size(), FrameTracker::kMaxSamples / 4);
  EXPECT_EQ(fly.front().t_s, 0.0);
  EXPECT_GE(fly.back().t_s, 10.0 * (n - 1) - 10.0 * 64);   // within the last doubled period
  for (std::size_t i = 1; i < fly.size(); ++i) EXPECT_LT(fly[i - 1].t_s, fly[i].t_s);
}
