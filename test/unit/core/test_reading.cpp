#include <gtest/gtest.h>

#include "lost/core/reading.hpp"

using namespace lost::core;

namespace {
// A trail of Event 0 along the x axis, d falling toward +x: the goal lies that way.
struct TrailAlongX {
  Trail trail{1.5, 240.0, 1000};
  TrailReader reader{ReadingParams{}, 1.5, 1};
  TrailAlongX() {
    for (int i = 0; i <= 20; ++i) trail.add_crumb(Crumb{0, {1.0 * i, 0.0}, 100.0 - 4.0 * i, 0.0, 0.0, false});
  }
};
}  // namespace

TEST(TrailReader, GivesTheLowestDInReach) {
  TrailAlongX s;
  const auto hint = s.reader.read(s.trail, 0, {5.0, 0.0}, 1.0);
  ASSERT_TRUE(hint);
  EXPECT_DOUBLE_EQ(hint->d, 100.0 - 4.0 * 6);   // the crumb 1 m ahead, not the one underfoot
}

TEST(TrailReader, NeverClimbsBackToAHigherDThanItHasReached) {
  TrailAlongX s;
  // At the trail's end the best crumb in reach is underfoot: d = 20 is reached.
  ASSERT_TRUE(s.reader.read(s.trail, 0, {19.8, 0.0}, 1.0));
  // Back at 17 m (within forget_distance_m), every crumb in reach has d > 20: no hint.
  EXPECT_FALSE(s.reader.read(s.trail, 0, {17.0, 0.0}, 2.0));
  // Far enough away the memory clears and the trail leads again.
  EXPECT_TRUE(s.reader.read(s.trail, 0, {14.0, 0.0}, 3.0));
}

TEST(TrailReader, SetsTheTrailAsideWhereItSaysTheGoalIsButNoEventCame) {
  TrailAlongX s;
  s.trail.add_crumb(Crumb{0, {25.0, 0.0}, 2.0, 0.0, 0.0, false});   // "the goal is here"
  EXPECT_FALSE(s.reader.read(s.trail, 0, {25.1, 0.0}, 10.0));
  EXPECT_FALSE(s.reader.read(s.trail, 0, {20.0, 0.0}, 10.0 + ReadingParams{}.search_s - 1.0));   // still searching
  EXPECT_TRUE(s.reader.read(s.trail, 0, {20.0, 0.0}, 10.0 + ReadingParams{}.search_s + 1.0));
}

TEST(TrailReader, SetsTheTrailAsideWhenTheHintsStopGettingBetter) {
  TrailAlongX s;
  const ReadingParams p;
  // Beside the trail (0.9 m off it, never within reach of its crumbs), pacing 2 m to and fro.
  for (double t = 0.0; t <= p.stuck_after_s; t += 1.0)
    ASSERT_TRUE(s.reader.read(s.trail, 0, {12.5 - 2.0 * (static_cast<int>(t) % 2), 0.9}, t)) << t;
  EXPECT_FALSE(s.reader.read(s.trail, 0, {12.5, 0.9}, p.stuck_after_s + 1.0));
}

TEST(TrailReader, ANewGoalForgetsTheSearchAndTheProgress) {
  TrailAlongX s;
  s.trail.add_crumb(Crumb{0, {25.0, 0.0}, 2.0, 0.0, 0.0, false});
  EXPECT_FALSE(s.reader.read(s.trail, 0, {25.1, 0.0}, 10.0));   // searching now
  s.reader.new_goal();
  EXPECT_TRUE(s.reader.read(s.trail, 0, {20.0, 0.0}, 11.0));
}
