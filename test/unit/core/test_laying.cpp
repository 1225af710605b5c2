#include <gtest/gtest.h>

#include "lost/core/laying.hpp"

using namespace lost::core;

TEST(CrumbClock, EverySPeriodOnlyWhileMoving) {
  CrumbClock clock(4.0, 0.2, 0.0, 0.0);
  EXPECT_FALSE(clock.due(3.9, 1.0));
  EXPECT_TRUE(clock.due(4.0, 1.0));
  EXPECT_FALSE(clock.due(8.0, 1.1));   // moved only 0.1 m: not moving, no crumb
  EXPECT_TRUE(clock.due(12.0, 1.5));
}

struct LayingScene {
  EventSet events{{"source", "home"}};
  EventId source = 0, home = 1;
  Trail trail{1.5, 240.0, 100};
  TaskCycle task{{source, home}, home, 0.0, 0.0};
  LayingScene() {
    trail.experience(home, {0.0, 0.0}, 0.0);
    task.experience(source, 100.0, 25.0);
    trail.experience(source, {20.0, 10.0}, 100.0);
  }
};

TEST(TemporaryTrail, AllPlacesPlusOneCrumbOfTheLastEvent) {
  LayingScene s;
  const auto crumbs = crumbs_to_drop(s.task, s.trail, {15.0, 8.0}, 130.0, false);
  ASSERT_EQ(crumbs.size(), 1u);
  EXPECT_EQ(crumbs[0].event, s.source);
  EXPECT_DOUBLE_EQ(crumbs[0].d, 30.0);   // elapsed time since the last Event
  EXPECT_DOUBLE_EQ(crumbs[0].t_created, 130.0);
  const TrailPacket p = temporary_trail("ant", 7, 130.0, s.trail, crumbs, s.events);
  EXPECT_EQ(p.robot, "ant");
  EXPECT_EQ(p.seq, 7u);
  ASSERT_EQ(p.places.size(), 2u);
  EXPECT_EQ(p.places[0].event, "source");
  EXPECT_EQ(p.places[0].location, Vec2(20.0, 10.0));
  EXPECT_EQ(p.places[1].event, "home");
  ASSERT_EQ(p.crumbs.size(), 1u);
  EXPECT_EQ(p.crumbs[0].event, "source");
  EXPECT_EQ(p.crumbs[0].location, Vec2(15.0, 8.0));
}

TEST(TemporaryTrail, OneCrumbPerKnownEventOption) {
  LayingScene s;
  const auto crumbs = crumbs_to_drop(s.task, s.trail, {15.0, 8.0}, 130.0, true);
  ASSERT_EQ(crumbs.size(), 2u);
  EXPECT_EQ(crumbs[0].event, s.source);
  EXPECT_DOUBLE_EQ(crumbs[0].d, 30.0);
  EXPECT_EQ(crumbs[1].event, s.home);
  EXPECT_DOUBLE_EQ(crumbs[1].d, 130.0);
}

TEST(TemporaryTrail, NoCrumbBeforeTheFirstEvent) {
  const EventId source = 0, home = 1;
  const TaskCycle task{{source, home}, std::nullopt, 0.0, 0.0};
  const Trail trail{1.5, 240.0, 100};
  EXPECT_TRUE(crumbs_to_drop(task, trail, {3.0, 1.0}, 20.0, false).empty());
  EXPECT_TRUE(crumbs_to_drop(task, trail, {3.0, 1.0}, 20.0, true).empty());
}
