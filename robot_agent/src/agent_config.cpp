#include "lost/agent/agent_config.hpp"

#include "lost/dds/interfaces.hpp"
#include "lost/sim/params_yaml.hpp"
#include "lost/sim/yaml_keys.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lost::agent {

namespace {
using sim::yaml::KeyError;
using sim::yaml::bounded;
using sim::yaml::only_keys;
using sim::yaml::value;

std::filesystem::path relative_to(const std::filesystem::path& file, const std::string& p) {
  std::filesystem::path path(p);
  return path.is_relative() ? file.parent_path() / path : path;
}
bool valid_server_address(const std::string& s) {
  unsigned a, b, c, d, port;
  char end;
  return std::sscanf(s.c_str(), "%u.%u.%u.%u:%u%c", &a, &b, &c, &d, &port, &end) == 5 && a < 256 && b < 256 &&
         c < 256 && d < 256 && port > 0 && port < 65536;
}
// dds.interfaces: a list of interface names or IPv4 addresses. Whether this
// host has them is the DDS edge's to decide, when the participant starts.
std::vector<std::string> interface_list(const YAML::Node& node) {
  if (!node.IsSequence()) throw KeyError{"dds.interfaces", "must be a list of interface names or IPv4 addresses"};
  if (node.size() > 64) throw KeyError{"dds.interfaces", "must hold at most 64 entries"};
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string field = "dds.interfaces[" + std::to_string(i) + "]";
    if (!node[i].IsScalar()) throw KeyError{field, "must be an interface name or an IPv4 address"};
    const auto entry = node[i].as<std::string>();
    if (!dds::is_interface_entry(entry)) throw KeyError{field, "'" + entry + "' is not an interface name or an IPv4 address"};
    out.push_back(entry);
  }
  return out;
}
}  // namespace

core::Expected<AgentFileConfig, sim::FileError> load_agent_config(const std::filesystem::path& path,
                                                                  const Overrides& overrides) {
  auto fail = [&](std::string field, std::string message) {
    return core::Error<sim::FileError>{sim::FileError{path.string(), std::move(field), std::move(message)}, {}};
  };
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    return fail("", "cannot open the config file");
  } catch (const YAML::Exception& e) {
    return fail("", std::string("not valid YAML: ") + e.what());
  }
  AgentFileConfig c;
  c.file = path;
  try {
    only_keys(doc, "", {"name", "team", "domain", "driver", "lost", "controller", "reading", "dds", "log",
                        "max_trails_per_s", "state_dir"});
    c.name = value<std::string>(doc, "name", "", "");
    c.team = value<std::string>(doc, "team", "", c.team);
    c.domain = static_cast<int>(bounded(doc, "domain", "", 0, 0, 232));
    c.max_trails_per_s = bounded(doc, "max_trails_per_s", "", c.max_trails_per_s, 0.01, 1000);
    if (doc["state_dir"]) c.state_dir = relative_to(path, value<std::string>(doc, "state_dir", "", ""));
    if (const YAML::Node d = doc["driver"]) {
      only_keys(d, "driver", {"kind", "scenario", "robot", "time_scale", "epoch"});
      c.driver_kind = value<std::string>(d, "kind", "driver", c.driver_kind);
      if (c.driver_kind != "sim") throw KeyError{"driver.kind", "'" + c.driver_kind + "' is not a driver (sim)"};
      if (d["scenario"]) c.scenario = relative_to(path, value<std::string>(d, "scenario", "driver", ""));
      c.robot = value<std::string>(d, "robot", "driver", "");
      c.time_scale = bounded(d, "time_scale", "driver", 1.0, 0.01, 1000.0);
      c.epoch = bounded(d, "epoch", "driver", 0.0, 0.0, 1e11);
    }
    if (c.driver_kind == "sim" && c.scenario.empty()) throw KeyError{"driver.scenario", "missing (the sim driver needs a scenario)"};
    if (const YAML::Node l = doc["lost"]) c.lost = sim::read_lost_params(l);
    if (const YAML::Node n = doc["controller"]) c.controller = sim::read_controller_params(n);
    if (const YAML::Node n = doc["reading"]) c.reading = sim::read_reading_params(n);
    if (const YAML::Node d = doc["dds"]) {
      only_keys(d, "dds", {"profiles", "participant_profile", "discovery_server", "interfaces"});
      if (d["profiles"]) c.profiles = relative_to(path, value<std::string>(d, "profiles", "dds", ""));
      c.participant_profile = value<std::string>(d, "participant_profile", "dds", c.participant_profile);
      c.discovery_server = value<std::string>(d, "discovery_server", "dds", "");
      if (!c.discovery_server.empty() && !valid_server_address(c.discovery_server))
        throw KeyError{"dds.discovery_server", "'" + c.discovery_server + "' is not IPV4:PORT"};
      if (const YAML::Node i = d["interfaces"]) c.interfaces = interface_list(i);
    }
    if (const YAML::Node l = doc["log"]) {
      only_keys(l, "log", {"level"});
      c.log_level = value<std::string>(l, "level", "log", c.log_level);
    }
  } catch (const KeyError& e) {
    return fail(e.field, e.message);
  } catch (const YAML::Exception& e) {
    return fail("", std::string("malformed: ") + e.what());
  }
  if (overrides.name) c.name = *overrides.name;
  if (overrides.domain) c.domain = *overrides.domain;
  if (overrides.log_level) c.log_level = *overrides.log_level;
  if (!core::is_plain_name(c.name)) return fail("name", "required: 1 to 32 letters, digits, '_', '-' or '.'");
  if (c.team.empty() || c.team.size() > 64) return fail("team", "must be 1 to 64 characters");
  if (c.domain < 0 || c.domain > 232) return fail("domain", "must be in [0, 232]");
  if (c.robot.empty()) c.robot = c.name;
  return c;
}

}  // namespace lost::agent
