#include "lost/dds/discovery_servers.hpp"

#include <arpa/inet.h>

#include <charconv>

namespace lost::dds {

namespace {
using Result = core::Expected<std::vector<DiscoveryServer>, DiscoveryServerError>;

core::Error<DiscoveryServerError> bad(std::size_t position, const std::string& entry, const char* why) {
  return {DiscoveryServerError::bad_entry, "entry " + std::to_string(position) + " '" + entry + "': " + why};
}
}  // namespace

Result parse_discovery_servers(const std::string& text) {
  std::vector<DiscoveryServer> out;
  std::size_t position = 0, begin = 0;
  for (;; ++position) {
    const std::size_t end = std::min(text.find(';', begin), text.size());
    if (position >= kMaxDiscoveryServers)
      return core::Error<DiscoveryServerError>{DiscoveryServerError::too_many,
                                               "more than " + std::to_string(kMaxDiscoveryServers) + " positions"};
    const std::string entry = text.substr(begin, end - begin);
    if (!entry.empty()) {
      const std::size_t colon = entry.rfind(':');
      if (colon == std::string::npos) return bad(position, entry, "expected IPV4:PORT");
      const std::string host = entry.substr(0, colon);
      in_addr address{};
      if (inet_pton(AF_INET, host.c_str(), &address) != 1) return bad(position, entry, "not an IPv4 address");
      unsigned port = 0;
      const char* first = entry.data() + colon + 1;
      const char* last = entry.data() + entry.size();
      const auto [stop, error] = std::from_chars(first, last, port);
      if (first == last || error != std::errc{} || stop != last || port == 0 || port > 65535)
        return bad(position, entry, "the port must be 1 to 65535");
      out.push_back(DiscoveryServer{static_cast<unsigned>(position), host, static_cast<std::uint16_t>(port)});
    }
    if (end == text.size()) break;
    begin = end + 1;
  }
  if (out.empty()) return core::Error<DiscoveryServerError>{DiscoveryServerError::empty, "'" + text + "' names no server"};
  return out;
}

}  // namespace lost::dds
