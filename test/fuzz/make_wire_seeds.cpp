// Writes the wire targets' seed corpora (test/fuzz/corpus/{trail_msg,team_msgs}):
// real samples serialized with the generated type support, as a reader takes
// them. Run once when the IDL changes:  build-fuzz/bin/make_wire_seeds test/fuzz/corpus
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "lost/dds/convert.hpp"
#include "lost/msg/lostPubSubTypes.h"

namespace {
lost::msg::Place place(const char* event, double x, double y) {
  lost::msg::Place p;
  p.event(event);
  p.x(x);
  p.y(y);
  return p;
}

template <class Type, class Msg>
void save(const std::filesystem::path& file, Msg& m, const std::string& prefix = "") {
  Type type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  if (!type.serialize(&m, &payload)) throw std::runtime_error("cannot serialize " + file.string());
  std::ofstream out(file, std::ios::binary);
  out << prefix;
  out.write(reinterpret_cast<const char*>(payload.data), payload.length);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_wire_seeds CORPUS_DIR\n");
    return 2;
  }
  const std::filesystem::path root = argv[1];
  std::filesystem::create_directories(root / "trail_msg");
  std::filesystem::create_directories(root / "team_msgs");
  using lost::core::TrailPacket;
  // Two Places in common with the receiver's home, a crumb each way; one Place only; a full one.
  const TrailPacket two{"bug", 7, 120.0, {{"home", {1.0, 2.0}}, {"source", {31.0, 2.5}}},
                        {{"source", {10.0, 2.2}, 21.0, 100.0}, {"home", {12.0, 2.3}, 11.0, 104.0}}};
  const TrailPacket one{"fly", 1, 30.0, {{"home", {0.0, 0.0}}}, {{"home", {3.0, 0.5}, 3.0, 29.0}}};
  TrailPacket full{"tanis", 99, 900.0, {}, {}};
  for (int i = 0; i < 16; ++i) full.places.push_back({i % 2 ? "source" : "home", {1.0 * i, -2.0 * i}});
  for (int i = 0; i < 16; ++i) full.crumbs.push_back({i % 2 ? "source" : "home", {0.5 * i, 0.25 * i}, 1.0 * i, 880.0 + i});
  int k = 0;
  for (const TrailPacket* p : {&two, &one, static_cast<const TrailPacket*>(&full)}) {
    auto m = lost::dds::to_msg(*p);
    save<lost::msg::TrailMsgPubSubType>(root / "trail_msg" / ("trail" + std::to_string(k++)), m);
  }
  // team_msgs: the first byte chooses the type (0 trip, 1 status, 2 event).
  auto trip = lost::dds::to_msg(lost::report::TripRow{"bug", 3, "home", "source", 100.0, 160.0, 31.5});
  save<lost::msg::TripEventPubSubType>(root / "team_msgs" / "trip", trip, std::string(1, '\0'));
  lost::msg::AgentStatus status;
  status.robot("bug");
  status.stamp(161.0);
  status.state("navigate");
  status.goal("home");
  status.last_event("source");
  status.last_event_time(160.0);
  status.places().push_back(place("home", 1.0, 2.0));
  status.places().push_back(place("source", 31.0, 2.5));
  status.task().push_back("source");
  status.task().push_back("home");
  status.trips(4);
  status.distance(140.0);
  save<lost::msg::AgentStatusPubSubType>(root / "team_msgs" / "status", status, std::string(1, '\1'));
  lost::msg::TaskEvent event;
  event.robot("ant");
  event.event("source");
  save<lost::msg::TaskEventPubSubType>(root / "team_msgs" / "event", event, std::string(1, '\2'));
  std::printf("make_wire_seeds: wrote %s/{trail_msg,team_msgs}\n", root.c_str());
  return 0;
}
