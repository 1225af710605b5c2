#pragma once
// The discovery servers a participant is a client of (an agent config's
// dds.discovery_server, lost-monitor's and lost-ctl's --discovery-server),
// written as ROS 2 writes ROS_DISCOVERY_SERVER: IPV4:PORT entries separated
// by ';', each entry's position in the list the id of its server (the ID of
// `fastdds discovery -i ID`, which fixes the server's GUID prefix), and an
// empty position no server:
//
//   "10.0.0.5:11811"                   server 0
//   ";10.0.0.6:11811"                  server 1 alone
//   "10.0.0.5:11811;10.0.0.6:11811"    servers 0 and 1: discovery goes on
//                                      while either runs
//
// A large team may split its clients over several servers that are clients
// of each other (deploy/dds/README.md): each server then relays to its share.
//
// Use: parse_discovery_servers() at the edge, where the text is read, so a
// wrong entry is an error that names it.
#include <cstdint>
#include <string>
#include <vector>

#include "lost/core/expected.hpp"

namespace lost::dds {

struct DiscoveryServer {
  unsigned id = 0;          // position in the list: fastdds discovery -i ID
  std::string ipv4;         // dotted quad
  std::uint16_t port = 0;   // UDP, 1 to 65535
};

enum class DiscoveryServerError { empty, bad_entry, too_many };

// At most this many positions: Fast DDS 2.9 puts the id in one byte of the
// server's GUID prefix, and its tool takes ids 0 to 255.
inline constexpr std::size_t kMaxDiscoveryServers = 256;

// The servers `text` lists, in id order. The error's message names the
// first entry that is not IPV4:PORT (by its position), or says the list
// names no server.
core::Expected<std::vector<DiscoveryServer>, DiscoveryServerError> parse_discovery_servers(const std::string& text);

}  // namespace lost::dds
