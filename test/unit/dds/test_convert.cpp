// The one wire/core conversion (dds/convert.hpp): a status goes out and comes
// back with every field it carries, and an Agent's status is what it knows.
#include <gtest/gtest.h>

#include "lost/core/agent.hpp"
#include "lost/dds/convert.hpp"

using namespace lost;

TEST(Convert, AStatusComesBackFromTheWireWhole) {
  report::StatusRow row;
  row.robot = "bug";
  row.stamp_s = 161.5;
  row.state = "follow";
  row.goal = "home";
  row.last_event = "source";
  row.last_event_s = 150.0;
  row.position = {1.5, -2.25};
  row.places = {{"home", {0.0, 0.0}}, {"source", {10.0, 3.0}}};
  row.trips = 7;
  row.distance_m = 321.5;
  row.trails_sent = 40;
  row.trails_received = 80;
  row.trails_merged = 75;
  row.rejected = 5;
  row.rejected_by_reason = {{"throttled", 3}, {"stale", 2}};
  row.task = {"source", "home"};
  row.started_s = 30.0;
  row.outside_event = "home";
  row.outside_event_s = 100.0;
  row.hint = report::StatusRow::Hint{"ant", {4.0, 5.0}, 42.5};
  const report::StatusRow back = dds::from_msg(dds::to_msg(row));
  EXPECT_EQ(back.robot, row.robot);
  EXPECT_DOUBLE_EQ(back.stamp_s, row.stamp_s);
  EXPECT_EQ(back.state, row.state);
  EXPECT_EQ(back.goal, row.goal);
  EXPECT_EQ(back.last_event, row.last_event);
  EXPECT_DOUBLE_EQ(back.last_event_s, row.last_event_s);
  EXPECT_EQ(back.position, row.position);
  ASSERT_EQ(back.places.size(), 2u);
  EXPECT_EQ(back.places[1].event, "source");
  EXPECT_EQ(back.places[1].location, row.places[1].location);
  EXPECT_EQ(back.trips, row.trips);
  EXPECT_DOUBLE_EQ(back.distance_m, row.distance_m);
  EXPECT_EQ(back.trails_sent, row.trails_sent);
  EXPECT_EQ(back.trails_received, row.trails_received);
  EXPECT_EQ(back.trails_merged, row.trails_merged);
  EXPECT_EQ(back.rejected, row.rejected);   // summed again from the reasons
  EXPECT_EQ(back.rejected_by_reason, row.rejected_by_reason);
  EXPECT_EQ(back.task, row.task);
  EXPECT_DOUBLE_EQ(back.started_s, row.started_s);
  EXPECT_EQ(back.outside_event, row.outside_event);
  EXPECT_DOUBLE_EQ(back.outside_event_s, row.outside_event_s);
  ASSERT_TRUE(back.hint);
  EXPECT_EQ(back.hint->from, "ant");
  EXPECT_EQ(back.hint->position, row.hint->position);
  EXPECT_DOUBLE_EQ(back.hint->d, 42.5);
}

TEST(Convert, AnAgentsStatusIsWhatItKnowsAndItsHostsRejectionsAddUp) {
  core::AgentConfig config;
  config.name = "ant";
  config.task = {"source", "home"};
  config.start_event = "home";
  const core::Agent agent(config, 5.0);
  core::RejectCounts at_edge{};
  at_edge[static_cast<std::size_t>(core::Reject::throttled)] = 4;
  const report::StatusRow row = report::status_row(agent, 6.0, at_edge);
  EXPECT_EQ(row.robot, "ant");
  EXPECT_DOUBLE_EQ(row.stamp_s, 6.0);
  EXPECT_EQ(row.goal, "source");
  EXPECT_EQ(row.last_event, "home");
  ASSERT_EQ(row.places.size(), 1u);   // home, where it started
  EXPECT_EQ(row.places[0].event, "home");
  EXPECT_EQ(row.task, (std::vector<std::string>{"source", "home"}));
  EXPECT_EQ(row.rejected, 4u);
  ASSERT_EQ(row.rejected_by_reason.size(), 1u);
  EXPECT_EQ(row.rejected_by_reason[0].first, "throttled");
  EXPECT_FALSE(row.hint);
  // The wire adds the heading and the trail's size to the same status.
  const msg::AgentStatus wire = dds::status_msg(agent, 6.0, at_edge);
  EXPECT_EQ(wire.robot(), "ant");
  EXPECT_EQ(wire.rejected().size(), 1u);
  EXPECT_EQ(wire.rejected()[0].count(), 4u);
  EXPECT_DOUBLE_EQ(wire.theta(), agent.pose().theta);
}
