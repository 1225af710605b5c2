// A test tool for system.wire_secrecy, one process per robot so that the
// trail crosses the wire (Fast DDS delivers within a process without it):
// `--as tanis` sends a known trail every 100 ms; `--as bug` takes them and
// exits 0 after --count of tanis's (5), or 1 if fewer came within --seconds.
// With --keystore, each uses its enclave. bench/security_cost.sh uses it for
// the latency: tanis stamps each trail with the wall clock, and bug prints
// the median, 95th percentile and maximum from write to take.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "lost/dds/convert.hpp"
#include "lost/dds/security.hpp"
#include "lost/dds/team_participant.hpp"

int main(int argc, char** argv) {
  CLI::App app{"wire_peer: tanis sends bug a known trail"};
  int domain = 0;
  double seconds = 30;
  int count = 5;
  std::string as, team = "lost", profiles, keystore;
  app.add_option("--as", as)->required()->check(CLI::IsMember({"tanis", "bug"}));
  app.add_option("--domain", domain)->required();
  app.add_option("--team", team);
  app.add_option("--profiles", profiles);
  app.add_option("--keystore", keystore);
  app.add_option("--seconds", seconds);
  app.add_option("--count", count)->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  lost::dds::ParticipantConfig config{domain, team, profiles, "lost_participant_local", as, {}, {}};
  if (!keystore.empty()) config.security_enclave = lost::dds::enclave_dir(keystore, as);
  lost::dds::Endpoints endpoints;
  endpoints.trail_writer = as == "tanis";
  endpoints.trail_reader = as == "bug";
  lost::dds::TeamParticipant p(config, endpoints);
  // The values the capture is searched for (test/system/wire_secrecy.sh).
  lost::core::TrailPacket trail{"tanis", 0, 100.0, {{"home", {12.5, -3.25}}, {"source", {40.125, 7.5}}},
                                {{"source", {123.456789, 98.7654321}, 17.25, 90.0}}};
  const auto wall = [] { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); };
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  if (as == "tanis") {
    while (std::chrono::steady_clock::now() < until) {
      auto m = lost::dds::to_msg(trail);
      m.stamp(wall());
      p.write(m);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return 0;
  }
  std::vector<double> latency_ms;
  lost::msg::TrailMsg m;
  while (static_cast<int>(latency_ms.size()) < count && std::chrono::steady_clock::now() < until) {
    p.wait(std::chrono::milliseconds(100));
    while (p.take(m))
      if (m.robot() == "tanis") latency_ms.push_back(1000.0 * (wall() - m.stamp()));
  }
  std::printf("wire_peer: bug took %zu of tanis's trails\n", latency_ms.size());
  if (!latency_ms.empty()) {
    std::sort(latency_ms.begin(), latency_ms.end());
    const auto at = [&](double q) { return latency_ms[std::min(latency_ms.size() - 1, std::size_t(q * latency_ms.size()))]; };
    std::printf("latency_ms p50 %.2f p95 %.2f max %.2f\n", at(0.5), at(0.95), latency_ms.back());
  }
  return static_cast<int>(latency_ms.size()) >= count ? 0 : 1;
}
