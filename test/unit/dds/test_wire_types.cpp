// The type support every participant registers (dds/wire_types.hpp): real
// samples pass the bounds walk and come back whole; bytes that claim more than
// the IDL allows, or more than they hold, are refused and counted, never thrown.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "lost/dds/convert.hpp"
#include "lost/dds/wire_types.hpp"

using namespace lost;

namespace {
template <class Type, class Msg>
std::vector<std::uint8_t> serialize(Msg& m) {
  Type type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  EXPECT_TRUE(type.serialize(&m, &payload));
  return {payload.data, payload.data + payload.length};
}
template <class Type, class Msg>
bool deserialize(const std::vector<std::uint8_t>& bytes, Msg& out, Type& type) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, &out);
}
msg::AgentStatus full_status() {
  msg::AgentStatus s;
  s.robot("bug");
  s.stamp(161.0);
  s.state("navigate");
  s.goal("home");
  s.last_event("source");
  for (int i = 0; i < 16; ++i) {
    msg::Place p;
    p.event("e" + std::to_string(i));
    p.x(i);
    s.places().push_back(p);
    msg::RejectCount r;
    r.reason("r" + std::to_string(i));
    s.rejected().push_back(r);
    s.body_faults().push_back(r);
    s.task().push_back("task" + std::to_string(i));
  }
  s.outside_event("source");
  s.outside_event_time(3.5);
  return s;
}
}  // namespace

TEST(WireTypes, RealSamplesOfEveryTypePassWhole) {
  core::TrailPacket full{"tanis", 9, 90.0, {}, {}};
  for (int i = 0; i < 16; ++i) full.places.push_back({"home" + std::to_string(i), {1.0 * i, 2.0}});
  for (int i = 0; i < 16; ++i) full.crumbs.push_back({"home" + std::to_string(i), {0.5, 0.25 * i}, 1.0 * i, 80.0 + i});
  auto trail = dds::to_msg(full);
  dds::TrailMsgType trail_type;
  msg::TrailMsg trail_back;
  ASSERT_TRUE(deserialize(serialize<msg::TrailMsgPubSubType>(trail), trail_back, trail_type));
  EXPECT_EQ(trail_back.crumbs().size(), 16u);
  EXPECT_DOUBLE_EQ(trail_back.crumbs()[15].t(), 95.0);

  auto status = full_status();
  dds::AgentStatusType status_type;
  msg::AgentStatus status_back;
  ASSERT_TRUE(deserialize(serialize<msg::AgentStatusPubSubType>(status), status_back, status_type));
  EXPECT_EQ(status_back.task().size(), 16u);
  EXPECT_EQ(status_back.outside_event().to_string(), "source");
  EXPECT_DOUBLE_EQ(status_back.outside_event_time(), 3.5);

  auto trip = dds::to_msg(report::TripRow{"bug", 3, "home", "source", 100.0, 160.0, 31.5});
  dds::TripEventType trip_type;
  msg::TripEvent trip_back;
  ASSERT_TRUE(deserialize(serialize<msg::TripEventPubSubType>(trip), trip_back, trip_type));
  EXPECT_DOUBLE_EQ(trip_back.distance(), 31.5);

  msg::TaskEvent event;
  event.robot("ant");
  event.event("source");
  dds::TaskEventType event_type;
  msg::TaskEvent event_back;
  ASSERT_TRUE(deserialize(serialize<msg::TaskEventPubSubType>(event), event_back, event_type));
  EXPECT_EQ(event_back.event().to_string(), "source");
  EXPECT_EQ(trail_type.refused() + status_type.refused() + trip_type.refused() + event_type.refused(), 0u);
}

TEST(WireTypes, BytesThatClaimTooMuchAreRefusedAndCounted) {
  dds::AgentStatusType type;
  msg::AgentStatus out;
  auto s = full_status();
  s.task().clear();
  auto bytes = serialize<msg::AgentStatusPubSubType>(s);
  // The task's count is the 4 bytes before the (aligned) start_time; claim 400 million Events.
  const auto task_count = [&] {
    msg::AgentStatus probe = s;
    probe.task().push_back("x");
    const auto with = serialize<msg::AgentStatusPubSubType>(probe);
    for (std::size_t i = 0; i + 4 <= bytes.size(); ++i)
      if (bytes[i] == 0 && with[i] == 1) return i;   // little-endian count 0 against 1
    return std::size_t{0};
  }();
  ASSERT_GT(task_count, 0u);
  auto huge = bytes;
  huge[task_count + 3] = 0x18;   // 0x18000000
  EXPECT_FALSE(deserialize(huge, out, type));
  EXPECT_EQ(type.refused(), 1u);

  // A name over 32 characters, a bad encapsulation, and bytes cut short.
  msg::TaskEvent e;
  e.robot("ant");
  e.event("source");
  auto event_bytes = serialize<msg::TaskEventPubSubType>(e);
  dds::TaskEventType event_type;
  msg::TaskEvent event_out;
  auto long_name = event_bytes;
  long_name[4] = 40;   // the robot's length, with its NUL
  EXPECT_FALSE(deserialize(long_name, event_out, event_type));
  auto bad_header = event_bytes;
  bad_header[0] = 7;
  EXPECT_FALSE(deserialize(bad_header, event_out, event_type));
  EXPECT_FALSE(deserialize(std::vector<std::uint8_t>(event_bytes.begin(), event_bytes.end() - 3), event_out, event_type));
  EXPECT_FALSE(deserialize(std::vector<std::uint8_t>{}, event_out, event_type));
  EXPECT_EQ(event_type.refused(), 4u);
}
