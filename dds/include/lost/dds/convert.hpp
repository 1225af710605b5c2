#pragma once
// The one place where wire types (lost::msg, generated) and core types meet.
// Conversions copy; they do not validate: core::check_packet does, at the edge.
#include "lost/core/agent.hpp"
#include "lost/core/merge.hpp"
#include "lost/report/report.hpp"
#include "lost/msg/lost.h"

namespace lost::dds {

msg::TrailMsg to_msg(const core::TrailPacket& packet);
core::TrailPacket from_msg(const msg::TrailMsg& m);

msg::TripEvent to_msg(const report::TripRow& trip);
report::TripRow from_msg(const msg::TripEvent& m);

msg::AgentStatus to_msg(const report::StatusRow& status);
report::StatusRow from_msg(const msg::AgentStatus& m);

// The agent's status at robot time `now` (report::status_row), with what only
// the wire carries: its heading and its trail's size. `at_edge` (counted
// outside the Agent, by the reader thread) adds to the Agent's rejections.
msg::AgentStatus status_msg(const core::Agent& agent, double now, const core::RejectCounts& at_edge);

}  // namespace lost::dds
