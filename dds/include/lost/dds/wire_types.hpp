#pragma once
// The generated type support of the LOST messages, made safe against hostile
// bytes (both found by test/fuzz):
//  - fastddsgen 2.3's deserialize() catches only a buffer that ends too soon:
//    a bad encapsulation byte throws fastcdr's BadParamException through Fast
//    DDS into the reading thread, and std::terminate ends the process;
//  - it, and fastcdr, size a sequence by the count the bytes claim before
//    reading one element: a 60-byte status claiming 400 million task Events
//    asks for gigabytes.
// Checked<T> first walks the bytes (within_bounds: every string and sequence
// within its IDL bound and inside the buffer), then deserializes, and turns any
// failure into "not a sample": deserialize() returns false, Fast DDS drops the
// sample from the reader's history (ReadTakeCommand), and refused() counts it.
#include <fastcdr/exceptions/Exception.h>

#include <atomic>
#include <cstdint>
#include <new>

#include "lost/msg/lostPubSubTypes.h"

namespace lost::dds {

// How many samples a type refused; read from any thread.
class Refusals {
 public:
  std::uint64_t refused() const { return refused_.load(std::memory_order_relaxed); }

 protected:
  void count() { refused_.fetch_add(1, std::memory_order_relaxed); }

 private:
  std::atomic<std::uint64_t> refused_{0};
};

// Whether CDR bytes of a sample of the type hold every string and sequence
// within its bound and within the bytes.
bool within_bounds(const msg::TrailMsg*, const std::uint8_t* data, std::size_t size);
bool within_bounds(const msg::TripEvent*, const std::uint8_t* data, std::size_t size);
bool within_bounds(const msg::AgentStatus*, const std::uint8_t* data, std::size_t size);
bool within_bounds(const msg::TaskEvent*, const std::uint8_t* data, std::size_t size);

template <class Generated>
class Checked : public Generated, public Refusals {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      if (within_bounds(static_cast<const typename Generated::type*>(nullptr), payload->data, payload->length) &&
          Generated::deserialize(payload, data))
        return true;
    } catch (const eprosima::fastcdr::exception::Exception&) {
    } catch (const std::bad_alloc&) {
    }
    count();
    return false;
  }
};

using TrailMsgType = Checked<msg::TrailMsgPubSubType>;
using TripEventType = Checked<msg::TripEventPubSubType>;
using AgentStatusType = Checked<msg::AgentStatusPubSubType>;
using TaskEventType = Checked<msg::TaskEventPubSubType>;

}  // namespace lost::dds
