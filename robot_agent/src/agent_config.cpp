#include "lost/agent/agent_config.hpp"

#include "lost/dds/discovery_servers.hpp"
#include "lost/dds/interfaces.hpp"
#include "lost/dds/security.hpp"
#include "lost/dds/profiles.hpp"
#include "lost/dds/run_folder.hpp"
#include "lost/sim/params_yaml.hpp"
#include "lost/sim/read_file.hpp"
#include "lost/sim/yaml_keys.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

namespace lost::agent {

namespace {
using sim::yaml::KeyError;
using sim::yaml::bounded;
using sim::yaml::only_keys;
using sim::yaml::plain_name;
using sim::yaml::whole;
using sim::yaml::value;

std::filesystem::path relative_to(const std::filesystem::path& file, const std::string& p) {
  std::filesystem::path path(p);
  return path.is_relative() ? file.parent_path() / path : path;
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
// dds.operators: a list of names (core::is_plain_name).
std::vector<std::string> name_list(const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence()) throw KeyError{key, "must be a list of names"};
  if (node.size() > 64) throw KeyError{key, "must hold at most 64 entries"};
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string field = key + "[" + std::to_string(i) + "]";
    if (!node[i].IsScalar() || !core::is_plain_name(node[i].as<std::string>()))
      throw KeyError{field, "must be a name: 1-32 letters, digits, '_', '-', '.'"};
    out.push_back(node[i].as<std::string>());
  }
  return out;
}
// driver: with kind ros2: ros2::Ros2Params, each key by its name (README).
ros2::Ros2Params ros2_params(const YAML::Node& d) {
  ros2::Ros2Params p;
  p.ros_domain = static_cast<int>(whole(d, "ros_domain", "driver", 0, 0, 232));
  p.ns = value<std::string>(d, "namespace", "driver", p.ns);
  p.cmd_vel = value<std::string>(d, "cmd_vel", "driver", p.cmd_vel);
  p.stamped = value<bool>(d, "stamped", "driver", p.stamped);
  p.odom = value<std::string>(d, "odom", "driver", p.odom);
  p.scan = value<std::string>(d, "scan", "driver", p.scan);
  p.events = value<std::string>(d, "events", "driver", p.events);
  p.use_sim_time = value<bool>(d, "use_sim_time", "driver", p.use_sim_time);
  p.stale_after_s = bounded(d, "stale_after_s", "driver", p.stale_after_s, 0.05, 60.0);
  p.max_speed_m_s = bounded(d, "max_speed_m_s", "driver", p.max_speed_m_s, 0.01, 10.0);
  p.max_turn_rad_s = bounded(d, "max_turn_rad_s", "driver", p.max_turn_rad_s, 0.01, 20.0);
  if (auto e = ros2::check(p)) throw KeyError{"driver." + e->key, e->message};
  return p;
}
std::vector<std::string> task_list(const YAML::Node& doc) {
  const YAML::Node t = doc["task"];
  if (!t.IsSequence() || t.size() == 0 || t.size() > 16) throw KeyError{"task", "expected a list of 1 to 16 Events"};
  std::vector<std::string> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!t[i].IsScalar() || !core::is_plain_name(t[i].as<std::string>()))
      throw KeyError{"task[" + std::to_string(i) + "]", "must be an Event: 1 to 32 letters, digits, '_', '-' or '.'"};
    out.push_back(t[i].as<std::string>());
  }
  return out;
}
}  // namespace

core::Expected<AgentFileConfig, sim::FileError> load_agent_config(const std::filesystem::path& path,
                                                                  const Overrides& overrides) {
  auto fail = [&](std::string field, std::string message) {
    return core::Error<sim::FileError>{sim::FileError{path.string(), std::move(field), std::move(message)}, {}};
  };
  const auto text = sim::read_file(path, "an agent config", sim::kMaxYamlBytes);
  if (!text) return text.error();
  YAML::Node doc;
  try {
    doc = YAML::Load(*text);
  } catch (const YAML::Exception& e) {
    return fail("", std::string("not valid YAML: ") + e.what());
  }
  AgentFileConfig c;
  c.file = path;
  std::filesystem::path security_keystore;   // dds.security, resolved once the name is final
  std::string security_enclave_name;
  try {
    only_keys(doc, "", {"name", "team", "domain", "task", "start_event", "driver", "lost", "controller", "reading", "compass", "dds",
                        "log", "max_trails_per_s", "state_dir"});
    c.name = value<std::string>(doc, "name", "", "");
    c.team = value<std::string>(doc, "team", "", c.team);
    c.domain = static_cast<int>(bounded(doc, "domain", "", 0, 0, 232));
    c.max_trails_per_s = bounded(doc, "max_trails_per_s", "", c.max_trails_per_s, 0.01, 1000);
    if (doc["task"]) c.task = task_list(doc);
    if (doc["start_event"]) {
      c.start_event = plain_name(doc, "start_event", "", std::nullopt, true);
      if (c.task && !c.start_event->empty() && std::find(c.task->begin(), c.task->end(), *c.start_event) == c.task->end())
        throw KeyError{"start_event", "'" + *c.start_event + "' is not in the task"};
    }
    if (doc["state_dir"]) c.state_dir = relative_to(path, value<std::string>(doc, "state_dir", "", ""));
    if (const YAML::Node d = doc["driver"]) {
      if (!d.IsMap()) throw KeyError{"driver", "expected a mapping"};
      c.driver_kind = value<std::string>(d, "kind", "driver", c.driver_kind);
      if (c.driver_kind == "sim") {
        only_keys(d, "driver", {"kind", "scenario", "robot", "time_scale", "epoch"});
        if (d["scenario"]) c.scenario = relative_to(path, value<std::string>(d, "scenario", "driver", ""));
        c.robot = value<std::string>(d, "robot", "driver", "");
        c.time_scale = bounded(d, "time_scale", "driver", 1.0, 0.01, 1000.0);
        c.epoch = bounded(d, "epoch", "driver", 0.0, 0.0, 1e11);
      } else if (c.driver_kind == "ros2") {
        only_keys(d, "driver", {"kind", "ros_domain", "namespace", "cmd_vel", "stamped", "odom", "scan", "events",
                                "use_sim_time", "stale_after_s", "max_speed_m_s", "max_turn_rad_s"});
        c.ros2 = ros2_params(d);
      } else {
        throw KeyError{"driver.kind", "'" + c.driver_kind + "' is not a driver (sim, ros2)"};
      }
    }
    if (c.driver_kind == "sim" && c.scenario.empty()) throw KeyError{"driver.scenario", "missing (the sim driver needs a scenario)"};
    if (const YAML::Node l = doc["lost"]) c.lost = sim::read_lost_params(l);
    if (const YAML::Node n = doc["controller"]) c.controller = sim::read_controller_params(n);
    if (const YAML::Node n = doc["reading"]) c.reading = sim::read_reading_params(n);
    if (const YAML::Node n = doc["compass"]) c.compass = sim::read_compass_params(n);
    if (const YAML::Node d = doc["dds"]) {
      only_keys(d, "dds",
                {"profiles", "participant_profile", "ros2_participant_profile", "discovery_server", "interfaces", "operators",
                 "security"});
      if (d["profiles"]) c.profiles = relative_to(path, value<std::string>(d, "profiles", "dds", ""));
      c.participant_profile = value<std::string>(d, "participant_profile", "dds", c.participant_profile);
      c.ros2_participant_profile = value<std::string>(d, "ros2_participant_profile", "dds", c.ros2_participant_profile);
      c.discovery_server = value<std::string>(d, "discovery_server", "dds", "");
      if (!c.discovery_server.empty())
        if (const auto servers = dds::parse_discovery_servers(c.discovery_server); !servers)
          throw KeyError{"dds.discovery_server", servers.error().message};
      if (const YAML::Node i = d["interfaces"]) c.interfaces = interface_list(i);
      if (const YAML::Node o = d["operators"]) c.operators = name_list(o, "dds.operators");
      if (const YAML::Node sec = d["security"]) {
        only_keys(sec, "dds.security", {"keystore", "enclave"});
        const auto keystore = value<std::string>(sec, "keystore", "dds.security", "");
        if (keystore.empty()) throw KeyError{"dds.security.keystore", "required with dds.security: a lost-keys keystore"};
        security_keystore = relative_to(path, keystore);
        security_enclave_name = value<std::string>(sec, "enclave", "dds.security", "");
        if (!security_enclave_name.empty() && !core::is_plain_name(security_enclave_name))
          throw KeyError{"dds.security.enclave", "'" + security_enclave_name + "' is not a name"};
      }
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
  if (c.profiles.empty()) {
    const auto found = dds::find_profiles("");
    c.profiles = found.path;
    c.profiles_from = found.from;
  }
  if (!c.profiles.empty()) {
    if (const auto names = dds::participant_profiles(c.profiles.string()); !names.error.empty())
      return fail("dds.profiles", names.error);
    if (auto why = dds::check_profiles(c.profiles.string(), c.participant_profile)) return fail("dds.participant_profile", *why);
    if (c.driver_kind == "ros2")
      if (auto why = dds::check_profiles(c.profiles.string(), c.ros2_participant_profile))
        return fail("dds.ros2_participant_profile", *why);
  }
  if (overrides.name) c.name = *overrides.name;
  if (overrides.domain) c.domain = *overrides.domain;
  if (overrides.log_level) c.log_level = *overrides.log_level;
  if (!core::is_plain_name(c.name)) return fail("name", "required: 1 to 32 letters, digits, '_', '-' or '.'");
  if (!core::is_plain_name(c.team)) return fail("team", "1 to 32 letters, digits, '_', '-' or '.'");
  if (c.domain < 0 || c.domain > 232) return fail("domain", "must be in [0, 232]");
  if (c.robot.empty()) c.robot = c.name;
  if (overrides.enclave_dir) c.security_enclave = *overrides.enclave_dir;
  else if (!security_keystore.empty())   // after --name: the enclave follows the robot
    c.security_enclave = dds::enclave_dir(security_keystore, security_enclave_name.empty() ? c.name : security_enclave_name);
  if (!c.security_enclave.empty())
    if (auto why = dds::check_enclave(c.security_enclave))
      return fail(overrides.enclave_dir ? "--enclave-dir" : "dds.security", *why);
  return c;
}

}  // namespace lost::agent
