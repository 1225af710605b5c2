#pragma once
// The type support of the LOST messages every TeamParticipant registers:
// the generated code, checked against hostile bytes (lost/wire/checked_type.hpp)
// by a walk over each type's fields and IDL bounds (idl/lost.idl).
#include <cstddef>
#include <cstdint>

#include "lost/msg/lostPubSubTypes.h"
#include "lost/wire/checked_type.hpp"

namespace lost::dds {

using wire::Refusals;

// Whether CDR bytes of a sample of the type hold every string and sequence
// within its bound and within the bytes.
bool trail_within_bounds(const std::uint8_t* data, std::size_t size);
bool trip_within_bounds(const std::uint8_t* data, std::size_t size);
bool status_within_bounds(const std::uint8_t* data, std::size_t size);
bool event_within_bounds(const std::uint8_t* data, std::size_t size);

using TrailMsgType = wire::Checked<msg::TrailMsgPubSubType, trail_within_bounds>;
using TripEventType = wire::Checked<msg::TripEventPubSubType, trip_within_bounds>;
using AgentStatusType = wire::Checked<msg::AgentStatusPubSubType, status_within_bounds>;
using TaskEventType = wire::Checked<msg::TaskEventPubSubType, event_within_bounds>;

}  // namespace lost::dds
