#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lost/core/team_mates.hpp"

using namespace lost::core;

namespace {
constexpr EventId home = 0, source = 1;
// A team-mate's trail: home at the origin, source 20 m along `bearing`, and
// one crumb saying its last Event (`event`) happened at `event_time`.
CheckedTrail mate_trail(double bearing, EventId event, double event_time, double now) {
  CheckedTrail t;
  t.places = {Place{home, {0.0, 0.0}, 0.0}, Place{source, {20.0 * std::cos(bearing), 20.0 * std::sin(bearing)}, 0.0}};
  t.crumbs = {Crumb{event, {1.0, 1.0}, now - event_time, now, 0.0, false}};
  return t;
}
}  // namespace

TEST(TeamMates, AMateKnowsTheFrameOnlyOnceItHasBeenBackToAPlace) {
  TeamMates mates;
  EXPECT_FALSE(mates.hear("bug", mate_trail(0.5, home, 0.0, 50.0)));
  EXPECT_FALSE(mates.hear("bug", mate_trail(0.5, home, 0.0, 54.0)));   // the same home visit
  EXPECT_FALSE(mates.any_knows_frame());
  EXPECT_FALSE(mates.bearing(home, source, 2.0));
  EXPECT_TRUE(mates.hear("bug", mate_trail(0.5, home, 300.0, 310.0)));   // home again: a loop
  EXPECT_TRUE(mates.any_knows_frame());
  EXPECT_FALSE(mates.hear("bug", mate_trail(0.5, home, 300.0, 314.0)));  // it knew already
  ASSERT_TRUE(mates.bearing(home, source, 2.0));
  EXPECT_NEAR(*mates.bearing(home, source, 2.0), 0.5, 1e-12);
  mates.clear();
  EXPECT_FALSE(mates.any_knows_frame());
}

TEST(TeamMates, TheBearingIsTheMeanOfTheMatesThatKnowTheFrame) {
  TeamMates mates;
  for (const auto& [name, bearing] : {std::pair{"bug", 0.4}, std::pair{"fly", 0.6}}) {
    mates.hear(name, mate_trail(bearing, source, 0.0, 10.0));
    mates.hear(name, mate_trail(bearing, source, 400.0, 410.0));
  }
  mates.hear("ant", mate_trail(2.0, home, 0.0, 10.0));   // not looped: does not count
  EXPECT_NEAR(*mates.bearing(home, source, 2.0), 0.5, 1e-9);
  EXPECT_FALSE(mates.bearing(home, source, 25.0));      // their Places are closer than that baseline
}

TEST(TeamMates, TheGoalIsCarriedThroughAPlaceBothKnow) {
  TeamMates mates;
  mates.hear("bug", mate_trail(0.0, home, 0.0, 10.0));
  mates.hear("bug", mate_trail(0.0, home, 400.0, 410.0));
  Trail own{1.5, 240.0, 100};
  EXPECT_FALSE(mates.goal_through(source, own));   // no common Place
  own.experience(home, {5.0, -3.0}, 0.0);
  const auto goal = mates.goal_through(source, own);
  ASSERT_TRUE(goal);
  EXPECT_NEAR(goal->x(), 25.0, 1e-9);
  EXPECT_NEAR(goal->y(), -3.0, 1e-9);
}
