// Fuzz target 2: the bytes of a TripEvent, AgentStatus or TaskEvent sample
// (the first byte chooses which), through the type support every participant
// registers (dds/wire_types.hpp), the
// edge conversion and the checks the monitor and the agent make; a trip the
// monitor accepts goes into its TripLog, a status into its TeamView, an Event
// into an Agent's step. Nothing a check lets through may be non-finite or
// carry a name a log cannot hold.
#include <cmath>

#include "fuzz_files.hpp"
#include "fuzz_wire.hpp"
#include "lost/core/events.hpp"
#include "lost/core/agent.hpp"
#include "lost/dds/convert.hpp"
#include "lost/monitor/logs.hpp"
#include "lost/report/team_view.hpp"
#include "lost/monitor/validate.hpp"
#include "lost/dds/wire_types.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t kind = data[0] % 3;
  ++data;
  --size;
  static lost::monitor::TripLog trips(lost::fuzz::scratch() / "trips.csv");
  static lost::report::TeamView view;
  if (kind == 0) {
    lost::msg::TripEvent m;
    if (!lost::fuzz::deserialize<lost::dds::TripEventType>(data, size, m)) return 0;
    const auto trip = lost::dds::from_msg(m);
    if (lost::monitor::check_trip(trip)) return 0;
    LOST_FUZZ_ASSERT(lost::core::is_plain_name(trip.robot) && lost::core::is_plain_name(trip.from));
    LOST_FUZZ_ASSERT(std::isfinite(trip.start_s) && std::isfinite(trip.end_s) && std::isfinite(trip.distance_m));
    if (trips.trips().size() > 10000) return 0;   // the file stays small
    trips.append(trip);
    view.on_trip(trip);
  } else if (kind == 1) {
    lost::msg::AgentStatus m;
    if (!lost::fuzz::deserialize<lost::dds::AgentStatusType>(data, size, m)) return 0;
    const auto status = lost::dds::from_msg(m);
    if (lost::monitor::check_status(status, lost::core::TrailLimits{})) return 0;
    LOST_FUZZ_ASSERT(lost::core::is_plain_name(status.robot));
    view.on_status(status, 100.0);
  } else {
    lost::msg::TaskEvent m;
    if (!lost::fuzz::deserialize<lost::dds::TaskEventType>(data, size, m)) return 0;
    // An agent hands the Events that name it to its Agent, which takes its goal's alone.
    lost::core::AgentConfig config;
    config.name = "ant";
    config.task = {"source", "home"};
    config.start_event = "home";
    lost::core::Agent agent(config, 0.0);
    const std::string events[] = {m.event().to_string()};
    lost::core::StepInput in;
    in.now = 1.0;
    in.events = events;
    agent.step(in);
    LOST_FUZZ_ASSERT(agent.task().trips() <= 1);
  }
  return 0;
}
