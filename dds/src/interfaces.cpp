#include "lost/dds/interfaces.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>

#include <algorithm>

namespace lost::dds {

namespace {
bool is_ipv4(const std::string& s) {
  in_addr a{};
  return inet_pton(AF_INET, s.c_str(), &a) == 1;
}

std::string known_names(const std::vector<HostInterface>& host) {
  std::vector<std::string> names;
  for (const auto& h : host)
    if (std::find(names.begin(), names.end(), h.name) == names.end()) names.push_back(h.name);
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}
}  // namespace

std::vector<HostInterface> host_ipv4_interfaces() {
  std::vector<HostInterface> out;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return out;
  for (const ifaddrs* i = list; i != nullptr; i = i->ifa_next) {
    if (i->ifa_addr == nullptr || i->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN] = {};
    const auto* in = reinterpret_cast<const sockaddr_in*>(i->ifa_addr);
    if (inet_ntop(AF_INET, &in->sin_addr, text, sizeof text) == nullptr) continue;
    out.push_back({i->ifa_name, text, (i->ifa_flags & IFF_UP) != 0});
  }
  freeifaddrs(list);
  return out;
}

bool is_interface_entry(const std::string& entry) {
  if (is_ipv4(entry)) return true;
  // Linux interface names: 1 to 15 bytes (IFNAMSIZ - 1), no '/', no blanks.
  if (entry.empty() || entry.size() >= IFNAMSIZ) return false;
  return std::all_of(entry.begin(), entry.end(), [](unsigned char ch) {
    return ch > ' ' && ch < 0x7f && ch != '/' && ch != ':';
  });
}

core::Expected<std::vector<std::string>, InterfaceError> interface_whitelist(const std::vector<std::string>& entries,
                                                                             const std::vector<HostInterface>& host) {
  using Error = core::Error<InterfaceError>;
  std::vector<std::string> addresses;
  auto add = [&](const std::string& a) {
    if (std::find(addresses.begin(), addresses.end(), a) == addresses.end()) addresses.push_back(a);
  };
  for (const auto& entry : entries) {
    if (entry.empty()) return Error{InterfaceError::empty, "an empty interface entry"};
    if (is_ipv4(entry)) {
      const auto it = std::find_if(host.begin(), host.end(), [&](const HostInterface& h) { return h.address == entry; });
      if (it == host.end())
        return Error{InterfaceError::unknown, "'" + entry + "' is not an IPv4 address of this host (interfaces: " +
                                                  known_names(host) + ")"};
      if (!it->up) return Error{InterfaceError::down, "'" + entry + "' is on " + it->name + ", which is down"};
      add(entry);
      continue;
    }
    bool named = false, up = false;
    for (const auto& h : host) {
      if (h.name != entry) continue;
      named = true;
      if (h.up) {
        up = true;
        add(h.address);
      }
    }
    if (!named)
      return Error{InterfaceError::unknown, "'" + entry + "' is no interface of this host with an IPv4 address (interfaces: " +
                                                known_names(host) + ")"};
    if (!up) return Error{InterfaceError::down, "interface '" + entry + "' is down"};
  }
  return addresses;
}

}  // namespace lost::dds
