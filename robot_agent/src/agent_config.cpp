#include "lost/agent/agent_config.hpp"

#include "lost/dds/interfaces.hpp"
#include "lost/sim/yaml_keys.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lost::agent {

namespace {
using sim::yaml::KeyError;
using sim::yaml::only_keys;

template <class T>
T get(const YAML::Node& node, const char* key, const std::string& where, T fallback) {
  const std::string field = where.empty() ? key : where + "." + key;
  const YAML::Node n = node[key];
  if (!n) return fallback;
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw KeyError{field, "has the wrong type"};
  }
}

double number(const YAML::Node& node, const char* key, const std::string& where, double fallback, double lo, double hi) {
  const double v = get<double>(node, key, where, fallback);
  if (!std::isfinite(v) || v < lo || v > hi)
    throw KeyError{where.empty() ? key : where + "." + key,
                   "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"};
  return v;
}

// A whole number in [lo, hi], read as a number first so that 2.5 or -1 is an
// error that names the key rather than a wrapped or truncated count.
std::size_t count(const YAML::Node& node, const char* key, const std::string& where, std::size_t fallback,
                  std::size_t lo, std::size_t hi) {
  const double v = number(node, key, where, static_cast<double>(fallback), static_cast<double>(lo),
                          static_cast<double>(hi));
  if (v != std::floor(v)) throw KeyError{where + "." + key, "must be a whole number"};
  return static_cast<std::size_t>(v);
}

core::LostParams lost_params(const YAML::Node& l) {
  core::LostParams p;
  only_keys(l, "lost", {"crumb_period_s", "decay_s", "read_radius_m", "min_move_m", "crumb_per_event", "policy",
                        "reanchor", "calibrate_drift", "recalibrate_path", "place_mean_visits", "drift_from_team",
                        "explore_by_team_goal", "explore_to_team_trail", "max_drift_deg_per_min",
                        "max_trail_crumbs"});
  p.crumb_period_s = number(l, "crumb_period_s", "lost", p.crumb_period_s, 0.1, 3600);
  p.decay_s = number(l, "decay_s", "lost", p.decay_s, 1, 86400);
  p.read_radius_m = number(l, "read_radius_m", "lost", p.read_radius_m, 0.1, 100);
  p.min_move_m = number(l, "min_move_m", "lost", p.min_move_m, 0, 100);
  p.crumb_per_event = get<bool>(l, "crumb_per_event", "lost", p.crumb_per_event);
  const auto policy = get<std::string>(l, "policy", "lost", "optimistic");
  const auto parsed = core::merge_policy_from_string(policy);
  if (!parsed) throw KeyError{"lost.policy", "'" + policy + "' is not optimistic, pessimistic or none"};
  p.policy = *parsed;
  p.reanchor = get<bool>(l, "reanchor", "lost", p.reanchor);
  p.calibrate_drift = get<bool>(l, "calibrate_drift", "lost", p.calibrate_drift);
  p.recalibrate_path = get<bool>(l, "recalibrate_path", "lost", p.recalibrate_path);
  p.place_mean_visits = count(l, "place_mean_visits", "lost", p.place_mean_visits, 1, 1000);
  p.drift_from_team = get<bool>(l, "drift_from_team", "lost", p.drift_from_team);
  p.explore_by_team_goal = get<bool>(l, "explore_by_team_goal", "lost", p.explore_by_team_goal);
  p.explore_to_team_trail = get<bool>(l, "explore_to_team_trail", "lost", p.explore_to_team_trail);
  p.max_drift_deg_per_min = number(l, "max_drift_deg_per_min", "lost", p.max_drift_deg_per_min, 0.01, 360);
  p.max_trail_crumbs = count(l, "max_trail_crumbs", "lost", p.max_trail_crumbs, 1000, 100'000'000);
  return p;
}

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
    only_keys(doc, "", {"name", "team", "domain", "driver", "lost", "dds", "log", "max_trails_per_s", "state_dir"});
    c.name = get<std::string>(doc, "name", "", "");
    c.team = get<std::string>(doc, "team", "", c.team);
    c.domain = static_cast<int>(number(doc, "domain", "", 0, 0, 232));
    c.max_trails_per_s = number(doc, "max_trails_per_s", "", c.max_trails_per_s, 0.01, 1000);
    if (doc["state_dir"]) c.state_dir = relative_to(path, get<std::string>(doc, "state_dir", "", ""));
    if (const YAML::Node d = doc["driver"]) {
      only_keys(d, "driver", {"kind", "scenario", "robot", "time_scale", "epoch"});
      c.driver_kind = get<std::string>(d, "kind", "driver", c.driver_kind);
      if (c.driver_kind != "sim") throw KeyError{"driver.kind", "'" + c.driver_kind + "' is not a driver (sim)"};
      if (d["scenario"]) c.scenario = relative_to(path, get<std::string>(d, "scenario", "driver", ""));
      c.robot = get<std::string>(d, "robot", "driver", "");
      c.time_scale = number(d, "time_scale", "driver", 1.0, 0.01, 1000.0);
      c.epoch = number(d, "epoch", "driver", 0.0, 0.0, 1e11);
    }
    if (c.driver_kind == "sim" && c.scenario.empty()) throw KeyError{"driver.scenario", "missing (the sim driver needs a scenario)"};
    if (const YAML::Node l = doc["lost"]) c.lost = lost_params(l);
    if (const YAML::Node d = doc["dds"]) {
      only_keys(d, "dds", {"profiles", "participant_profile", "discovery_server", "interfaces"});
      if (d["profiles"]) c.profiles = relative_to(path, get<std::string>(d, "profiles", "dds", ""));
      c.participant_profile = get<std::string>(d, "participant_profile", "dds", c.participant_profile);
      c.discovery_server = get<std::string>(d, "discovery_server", "dds", "");
      if (!c.discovery_server.empty() && !valid_server_address(c.discovery_server))
        throw KeyError{"dds.discovery_server", "'" + c.discovery_server + "' is not IPV4:PORT"};
      if (const YAML::Node i = d["interfaces"]) c.interfaces = interface_list(i);
    }
    if (const YAML::Node l = doc["log"]) {
      only_keys(l, "log", {"level"});
      c.log_level = get<std::string>(l, "level", "log", c.log_level);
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
