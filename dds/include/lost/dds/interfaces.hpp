#pragma once
// Which of this host's network interfaces the team's UDP transport may use
// (an agent config's dds.interfaces, lost-monitor's and lost-ctl's
// --interfaces). Fast DDS 2.9 matches its interface whitelist against IPv4
// addresses only, and a whitelist that matches none of the host's addresses
// silently means "every interface": so each entry, a name (wlan0) or an
// address (192.168.1.5), is resolved here, and one that this host lacks is an
// error rather than a team on every interface.
//
// Use: interface_whitelist(entries, host_ipv4_interfaces()) at the edge, and
// give its addresses to the transport.
#include <string>
#include <vector>

#include "lost/core/expected.hpp"

namespace lost::dds {

// One IPv4 address of one interface of this host.
struct HostInterface {
  std::string name;      // e.g. wlan0
  std::string address;   // dotted quad, e.g. 192.168.1.5
  bool up = false;
};

// The host's IPv4 addresses (getifaddrs), loopback included.
std::vector<HostInterface> host_ipv4_interfaces();

enum class InterfaceError { empty, unknown, down };

// True when `entry` looks like an interface name or a dotted IPv4 address:
// config loaders check the shape; resolution needs the host.
bool is_interface_entry(const std::string& entry);

// The IPv4 addresses that `entries` name on `host`, without duplicates, in
// the order given: a name gives every IPv4 address of that interface, an
// address itself. The error names the first entry that is not an up
// interface with an IPv4 address, or not an address of an up interface.
core::Expected<std::vector<std::string>, InterfaceError> interface_whitelist(const std::vector<std::string>& entries,
                                                                             const std::vector<HostInterface>& host);

}  // namespace lost::dds
