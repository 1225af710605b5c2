#include <gtest/gtest.h>

#include "lost/core/task_cycle.hpp"

using namespace lost::core;

TEST(TaskCycle, TwoPlaceShuttleYieldsTrips) {
  constexpr EventId home = 0, source = 1;
  TaskCycle task({source, home}, home, 5.0, 0.0);
  EXPECT_EQ(task.goal(), source);
  EXPECT_FALSE(task.experience(home, 10.0, 1.0));   // not the goal: nothing happens
  EXPECT_EQ(task.goal(), source);
  auto trip = task.experience(source, 130.0, 31.0);
  ASSERT_TRUE(trip);
  EXPECT_EQ(trip->index, 0u);
  EXPECT_EQ(trip->from, home);
  EXPECT_EQ(trip->to, source);
  EXPECT_DOUBLE_EQ(trip->start, 5.0);
  EXPECT_DOUBLE_EQ(trip->end, 130.0);
  EXPECT_DOUBLE_EQ(trip->distance, 31.0);
  EXPECT_EQ(task.goal(), home);
  auto back = task.experience(home, 260.0, 63.5);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->index, 1u);
  EXPECT_DOUBLE_EQ(back->distance, 32.5);
  EXPECT_EQ(task.trips(), 2u);
  EXPECT_EQ(task.last_event(), home);
}

TEST(TaskCycle, FourStepCycleOverThreePlaces) {
  constexpr EventId s1 = 0, home = 1, s2 = 2;
  TaskCycle task({s1, home, s2, home}, home, 0.0, 0.0);
  const EventId expected[] = {s1, home, s2, home, s1, home};
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(task.goal(), expected[i]) << i;
    ASSERT_TRUE(task.experience(expected[i], 10.0 * (i + 1), 0.0));
  }
  EXPECT_DOUBLE_EQ(*task.last_time_of(s2), 30.0);
  EXPECT_DOUBLE_EQ(*task.last_time_of(home), 60.0);
}

TEST(TaskCycle, ARobotThatKnowsNoEventStartsItsCycleAtTheFirstItMeets) {
  constexpr EventId s1 = 0, home = 1, s2 = 2;
  TaskCycle task({s1, home, s2, home}, std::nullopt, 3.0, 0.0);
  EXPECT_FALSE(task.last_event());
  EXPECT_DOUBLE_EQ(task.last_event_time(), 3.0);   // its switch-on
  EXPECT_EQ(task.goal(), s1);
  EXPECT_TRUE(task.accepts(s2));                  // any Event of the cycle will do
  EXPECT_FALSE(task.accepts(7));
  EXPECT_FALSE(task.experience(s2, 40.0, 9.0));   // began nowhere: no trip
  EXPECT_EQ(task.last_event(), s2);
  EXPECT_EQ(task.trips(), 0u);
  EXPECT_EQ(task.goal(), home);                   // the cycle goes on after s2
  EXPECT_FALSE(task.accepts(s1));
  auto trip = task.experience(home, 100.0, 24.0);
  ASSERT_TRUE(trip);
  EXPECT_EQ(trip->from, s2);
  EXPECT_DOUBLE_EQ(trip->start, 40.0);
  EXPECT_DOUBLE_EQ(trip->distance, 15.0);          // from the odometer at s2, not at switch-on
  EXPECT_EQ(task.goal(), s1);
}
