#include "lost/dds/wire_types.hpp"

namespace lost::dds {

namespace {
// Walks CDR bytes (the encapsulation header, then XCDR1 fields in either byte
// order, aligned from the end of the header as fastcdr does) to check that
// every string and sequence is within its IDL bound and inside the buffer.
class CdrWalk {
 public:
  CdrWalk(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {
    ok_ = size >= 4 && data[0] == 0 && (data[1] == 0 || data[1] == 1);
    little_ = ok_ && data[1] == 1;
  }
  bool ok() const { return ok_; }
  void string(std::size_t max_chars) {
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
  void f64(int n = 1) {
    for (int i = 0; i < n; ++i) {
      align(8);
      skip(8);
    }
  }
  // A sequence's count, checked against its bound (0 after a failure).
  std::uint32_t sequence(std::uint32_t max) {
    const std::uint32_t n = u32();
    if (n > max) ok_ = false;
    return ok_ ? n : 0;
  }

 private:
  static constexpr std::size_t kOrigin = 4;   // alignment counts from the end of the header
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

// The IDL bounds (idl/lost.idl): names 32 characters, 16 Places, Crumbs, reasons and task Events.
constexpr std::size_t kName = 32;
constexpr std::uint32_t kSeq = 16;

void place(CdrWalk& w) {
  w.string(kName);
  w.f64(2);
}
void reject_count(CdrWalk& w) {
  w.string(kName);
  w.u32();
}
}  // namespace

bool within_bounds(const msg::TrailMsg*, const std::uint8_t* data, std::size_t size) {
  CdrWalk w(data, size);
  w.string(kName);
  w.u32();
  w.f64();
  for (std::uint32_t i = 0, n = w.sequence(kSeq); i < n; ++i) place(w);
  for (std::uint32_t i = 0, n = w.sequence(kSeq); i < n; ++i) {
    w.string(kName);
    w.f64(4);
  }
  return w.ok();
}

bool within_bounds(const msg::TripEvent*, const std::uint8_t* data, std::size_t size) {
  CdrWalk w(data, size);
  w.string(kName);
  w.u32();
  w.string(kName);
  w.string(kName);
  w.f64(3);
  return w.ok();
}

bool within_bounds(const msg::AgentStatus*, const std::uint8_t* data, std::size_t size) {
  CdrWalk w(data, size);
  w.string(kName);
  w.f64();
  for (int i = 0; i < 3; ++i) w.string(kName);   // state, goal, last_event
  w.f64(4);                                       // last_event_time, x, y, theta
  for (std::uint32_t i = 0, n = w.sequence(kSeq); i < n; ++i) place(w);
  w.u32();
  w.f64();
  for (int i = 0; i < 4; ++i) w.u32();            // trails sent, received, merged; trail crumbs
  for (int s = 0; s < 2; ++s)                     // rejected, body_faults
    for (std::uint32_t i = 0, n = w.sequence(kSeq); i < n; ++i) reject_count(w);
  for (std::uint32_t i = 0, n = w.sequence(kSeq); i < n; ++i) w.string(kName);
  w.f64();
  w.string(kName);
  w.f64();
  return w.ok();
}

bool within_bounds(const msg::TaskEvent*, const std::uint8_t* data, std::size_t size) {
  CdrWalk w(data, size);
  w.string(kName);
  w.string(kName);
  return w.ok();
}

}  // namespace lost::dds
