#pragma once
// For the wire targets: an input's bytes become a sample's serialized payload
// and go through the type support a participant registers, as a reader takes them.
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace lost::fuzz {

// True when `Type` (a checked wire type) decodes the bytes into `out`.
template <class Type, class Msg>
bool deserialize(const std::uint8_t* data, std::size_t size, Msg& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  Type type;
  return type.deserialize(&payload, &out);
}

}  // namespace lost::fuzz
