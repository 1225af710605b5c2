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

// One tunable number or switch of a parameter struct, as a YAML key. A
// number's YAML value times `scale` is the member (degrees to radians for
// keys ending _deg).
template <class P>
struct Field {
  const char* key;
  double P::*number = nullptr;
  bool P::*flag = nullptr;
  double lo = 0.0, hi = 0.0, scale = 1.0;
};
template <class P>
Field<P> num(const char* key, double P::*m, double lo, double hi, double scale = 1.0) {
  return Field<P>{key, m, nullptr, lo, hi, scale};
}
template <class P>
Field<P> flag(const char* key, bool P::*m) {
  return Field<P>{key, nullptr, m, 0.0, 0.0, 1.0};
}

// Reads the keys `node` gives onto `p`; the others keep their values.
template <class P>
void read_fields(const YAML::Node& node, const std::string& where, const std::vector<Field<P>>& fields, P& p) {
  if (!node.IsMap()) throw KeyError{where, "expected a mapping"};
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    const auto f = std::find_if(fields.begin(), fields.end(), [&](const Field<P>& x) { return key == x.key; });
    if (f == fields.end()) throw KeyError{where + "." + key, "unknown key"};
    if (f->flag != nullptr)
      p.*(f->flag) = get<bool>(node, f->key, where, p.*(f->flag));
    else
      p.*(f->number) = number(node, f->key, where, p.*(f->number) / f->scale, f->lo, f->hi) * f->scale;
  }
}

core::ControllerParams controller_params(const YAML::Node& node) {
  using C = core::ControllerParams;
  const double deg = core::deg_to_rad(1.0);
  static const std::vector<Field<C>> fields = {
      num("cruise_speed", &C::cruise_speed, 0.01, 5.0),
      num("max_turn_rate", &C::max_turn_rate, 0.05, 10.0),
      num("full_speed_bearing_deg", &C::full_speed_bearing, 0.0, 90.0, deg),
      num("stop_bearing_deg", &C::stop_bearing, 1.0, 180.0, deg),
      num("body_radius", &C::body_radius, 0.05, 2.0),
      num("path_margin", &C::path_margin, 0.0, 1.0),
      num("open_distance", &C::open_distance, 0.2, 20.0),
      num("open_hysteresis", &C::open_hysteresis, 0.0, 5.0),
      num("dead_end_distance", &C::dead_end_distance, 0.1, 5.0),
      num("panic_gap", &C::panic_gap, 0.0, 1.0),
      num("clear_gap", &C::clear_gap, 0.0, 2.0),
      num("wall_keep", &C::wall_keep, 0.0, 5.0),
      num("behind_angle_deg", &C::behind_angle, 30.0, 180.0, deg),
      num("explore_commit_s", &C::explore_commit_s, 0.0, 600.0),
      flag("explore_by_memory", &C::explore_by_memory),
      num("explore_toward_goal", &C::explore_toward_goal, 0.0, 1.0),
      num("explore_look_ahead", &C::explore_look_ahead, 0.1, 20.0),
      num("explore_same_visit_s", &C::explore_same_visit_s, 0.0, 600.0),
      num("stuck_time_s", &C::stuck_time_s, 0.5, 600.0),
      num("hint_min_distance", &C::hint_min_distance, 0.0, 5.0),
      num("turn_done_angle_deg", &C::turn_done_angle, 1.0, 180.0, deg),
      num("blocked_hint_s", &C::blocked_hint_s, 0.0, 600.0),
      num("detour_free", &C::detour_free, 0.1, 5.0),
      num("pass_clearance", &C::pass_clearance, 0.0, 5.0),
      num("pass_look_ahead", &C::pass_look_ahead, 0.0, 20.0),
      num("keep_right", &C::keep_right, 0.0, 5.0),
      num("detour_max_s", &C::detour_max_s, 0.0, 600.0),
  };
  C p;
  read_fields(node, "controller", fields, p);
  if (!(p.stop_bearing > p.full_speed_bearing))
    throw KeyError{"controller.stop_bearing_deg", "must be more than controller.full_speed_bearing_deg"};
  return p;
}

core::ReadingParams reading_params(const YAML::Node& node) {
  using R = core::ReadingParams;
  static const std::vector<Field<R>> fields = {
      num("reach_radius_m", &R::reach_radius_m, 0.05, 10.0),
      num("forget_distance_m", &R::forget_distance_m, 0.1, 100.0),
      num("forget_after_s", &R::forget_after_s, 1.0, 3600.0),
      num("goal_d_s", &R::goal_d_s, 0.0, 3600.0),
      num("search_s", &R::search_s, 0.0, 3600.0),
      num("stuck_after_s", &R::stuck_after_s, 1.0, 3600.0),
      num("still_after_s", &R::still_after_s, 1.0, 3600.0),
      num("still_radius_m", &R::still_radius_m, 0.1, 50.0),
      num("meeting_radius_m", &R::meeting_radius_m, 0.0, 50.0),
  };
  R p;
  read_fields(node, "reading", fields, p);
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
    only_keys(doc, "", {"name", "team", "domain", "driver", "lost", "controller", "reading", "dds", "log",
                        "max_trails_per_s", "state_dir"});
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
    if (const YAML::Node n = doc["controller"]) c.controller = controller_params(n);
    if (const YAML::Node n = doc["reading"]) c.reading = reading_params(n);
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
