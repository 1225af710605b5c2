#pragma once
// Generated type support made safe against hostile bytes, for any IDL type
// (the LOST messages, dds/wire_types.hpp; the ROS 2 ones the driver reads,
// ros2/wire_types.hpp). Both faults below were found by test/fuzz:
//  - fastddsgen 2.3's deserialize() catches only a buffer that ends too soon:
//    a bad encapsulation byte throws fastcdr's BadParamException through Fast
//    DDS into the reading thread, and std::terminate ends the process;
//  - it, and fastcdr, size a sequence by the count the bytes claim before
//    reading one element: a 60-byte sample claiming 400 million elements asks
//    for gigabytes.
// Checked<Generated, Walk> first walks the bytes with Walk (a CdrWalk over
// the type's fields: every string and sequence within its bound and inside
// the buffer), then deserializes, and turns any failure into "not a sample":
// deserialize() returns false, Fast DDS drops the sample from the reader's
// history (ReadTakeCommand), and refused() counts it.
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <limits>
#include <new>

namespace lost::wire {

// Walks CDR bytes: the encapsulation header, then XCDR1 fields in either byte
// order, aligned from the end of the header as fastcdr does. Any field that
// does not fit, or breaks its bound, makes ok() false for good.
class CdrWalk {
 public:
  static constexpr std::size_t kUnbounded = std::numeric_limits<std::uint32_t>::max();

  CdrWalk(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {
    ok_ = size >= 4 && data[0] == 0 && (data[1] == 0 || data[1] == 1);
    little_ = ok_ && data[1] == 1;
  }
  bool ok() const { return ok_; }
  void string(std::size_t max_chars = kUnbounded) {
    const std::uint32_t length = u32();   // with its terminating NUL; 0 is an empty string too
    if (length > max_chars + 1) ok_ = false;
    skip(length);
  }
  std::uint32_t u32() {
    align(4);
    if (!need(4)) return 0;
    const std::uint8_t* p = data_ + pos_;
    pos_ += 4;
    return little_ ? p[0] | p[1] << 8 | p[2] << 16 | std::uint32_t{p[3]} << 24
                   : std::uint32_t{p[0]} << 24 | p[1] << 16 | p[2] << 8 | p[3];
  }
  void f32(int n = 1) { primitives(4, static_cast<std::size_t>(n)); }
  void f64(int n = 1) { primitives(8, static_cast<std::size_t>(n)); }
  // A sequence's count, checked against its bound (0 after a failure); its
  // elements are the caller's to walk.
  std::uint32_t sequence(std::uint32_t max) {
    const std::uint32_t n = u32();
    if (n > max) ok_ = false;
    return ok_ ? n : 0;
  }
  // A sequence of a primitive of `bytes` each, walked whole: its count within
  // `max` and its elements within the buffer.
  void primitive_sequence(std::size_t bytes, std::uint32_t max) {
    const std::uint32_t n = sequence(max);
    if (n > 0) primitives(bytes, n);
  }

 private:
  static constexpr std::size_t kOrigin = 4;   // alignment counts from the end of the header
  void primitives(std::size_t bytes, std::size_t n) {
    align(bytes);
    if (n > (size_ - std::min(size_, pos_)) / bytes) ok_ = false;
    skip(n * bytes);
  }
  void align(std::size_t n) { pos_ = kOrigin + (pos_ - kOrigin + n - 1) / n * n; }
  bool need(std::size_t n) {
    if (!ok_ || pos_ > size_ || size_ - pos_ < n) ok_ = false;
    return ok_;
  }
  void skip(std::size_t n) {
    if (need(n)) pos_ += n;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = kOrigin;
  bool ok_ = false, little_ = true;
};

// How many samples a type refused; read from any thread.
class Refusals {
 public:
  std::uint64_t refused() const { return refused_.load(std::memory_order_relaxed); }

 protected:
  void count() { refused_.fetch_add(1, std::memory_order_relaxed); }

 private:
  std::atomic<std::uint64_t> refused_{0};
};

template <class Generated, bool (*Walk)(const std::uint8_t* data, std::size_t size)>
class Checked : public Generated, public Refusals {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      if (Walk(payload->data, payload->length) && Generated::deserialize(payload, data)) return true;
    } catch (const eprosima::fastcdr::exception::Exception&) {
    } catch (const std::bad_alloc&) {
    }
    count();
    return false;
  }
};

}  // namespace lost::wire
