#include "lost/dds/wire_types.hpp"

namespace lost::dds {

namespace {
using wire::CdrWalk;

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

bool trail_within_bounds(const std::uint8_t* data, std::size_t size) {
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

bool trip_within_bounds(const std::uint8_t* data, std::size_t size) {
  CdrWalk w(data, size);
  w.string(kName);
  w.u32();
  w.string(kName);
  w.string(kName);
  w.f64(3);
  return w.ok();
}

bool status_within_bounds(const std::uint8_t* data, std::size_t size) {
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

bool event_within_bounds(const std::uint8_t* data, std::size_t size) {
  CdrWalk w(data, size);
  w.string(kName);
  w.string(kName);
  return w.ok();
}

}  // namespace lost::dds
