// Fuzz target 1: the bytes of a lost/trail sample as a reader takes them.
// They are deserialized with the type support every participant registers
// (dds/wire_types.hpp: the generated one, made safe), converted at the
// edge (dds::from_msg), handed to an Agent that knows two Places and then
// steps once; after every input the Trail's invariants hold: every crumb
// finite with d >= 0, no more crumbs than it may keep, receipt times in decay
// order, at most TrailLimits' Places, each finite.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "fuzz_files.hpp"
#include "fuzz_wire.hpp"
#include "lost/core/agent.hpp"
#include "lost/dds/convert.hpp"
#include "lost/dds/wire_types.hpp"

namespace {
// The receiving robot: task source -> home, home experienced at the origin.
lost::core::AgentConfig receiver() {
  lost::core::AgentConfig config;
  config.name = "ant";
  config.task = {"source", "home"};
  config.start_event = "home";
  return config;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  lost::msg::TrailMsg m;   // through the type every reader's participant registers
  if (!lost::fuzz::deserialize<lost::dds::TrailMsgType>(data, size, m)) return 0;

  static const lost::core::AgentConfig config = receiver();
  lost::core::Agent agent(config, 0.0);
  const lost::core::TrailPacket packet = lost::dds::from_msg(m);
  agent.receive(packet, 10.0);
  std::vector<float> ranges(181, 8.0f);
  lost::core::StepInput in;
  in.now = 10.1;
  in.odometry = {0.05, 0.05};
  in.scan = lost::core::ScanView{-std::numbers::pi / 2, std::numbers::pi / 180, 8.0, ranges};
  const std::vector<const lost::core::TrailPacket*> received{&packet};
  in.received = received;
  agent.step(in);

  const lost::core::TrailLimits limits;
  const auto& trail = agent.trail();
  double last_received = -INFINITY;
  std::size_t crumbs = 0;
  trail.for_each_crumb([&](const lost::core::Crumb& c) {
    LOST_FUZZ_ASSERT(std::isfinite(c.location.x()) && std::isfinite(c.location.y()));
    LOST_FUZZ_ASSERT(std::isfinite(c.d) && c.d >= 0.0);
    LOST_FUZZ_ASSERT(c.t_received >= last_received);
    last_received = c.t_received;
    ++crumbs;
  });
  LOST_FUZZ_ASSERT(crumbs == trail.crumb_count() && crumbs <= config.lost.max_trail_crumbs);
  LOST_FUZZ_ASSERT(trail.places().size() <= limits.max_places);
  for (const auto& p : trail.places()) LOST_FUZZ_ASSERT(std::isfinite(p.location.x()) && std::isfinite(p.location.y()));
  return 0;
}
