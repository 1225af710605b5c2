#include "lost/sim/scenario.hpp"

#include "lost/sim/params_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "lost/sim/distance_field.hpp"
#include "lost/sim/read_file.hpp"
#include "lost/sim/yaml_keys.hpp"

namespace lost::sim {

using core::Error;
using core::Expected;

const Place* Scenario::place(const std::string& event) const {
  for (const auto& p : places)
    if (p.event == event) return &p;
  return nullptr;
}

namespace {
using yaml::bounded;
using yaml::KeyError;
using yaml::number;
using yaml::only_keys;
using yaml::plain_name;

// Where the start Event is given, it must be one of the task's ("" means none).
void check_start_event(const std::string& e, const std::vector<std::string>& task, const std::string& field) {
  if (!e.empty() && std::find(task.begin(), task.end(), e) == task.end())
    throw KeyError{field, "'" + e + "' is not in the task"};
}

}  // namespace

Expected<Scenario, FileError> load_scenario(const std::filesystem::path& path, const BodyParams& body) {
  auto fail = [&](std::string field, std::string message) {
    return Error<FileError>{FileError{path.string(), std::move(field), std::move(message)}, {}};
  };
  const auto text = read_file(path, "a scenario file", kMaxYamlBytes);
  if (!text) return text.error();
  YAML::Node doc;
  try {
    doc = YAML::Load(*text);
  } catch (const YAML::Exception& e) {
    return fail("", std::string("not valid YAML: ") + e.what());
  }

  Scenario s;
  s.file = path;
  try {
    only_keys(doc, "", {"map", "places", "task", "start_event", "robots", "lost", "controller", "reading", "compass"});
    if (const YAML::Node n = doc["lost"]) s.lost = read_lost_params(n);
    if (const YAML::Node n = doc["controller"]) s.controller = read_controller_params(n);
    if (const YAML::Node n = doc["reading"]) s.reading = read_reading_params(n);
    if (const YAML::Node n = doc["compass"]) s.compass = read_compass_params(n);
    if (!doc["map"] || !doc["map"].IsScalar()) throw KeyError{"map", "missing (path of a map_server YAML)"};
    s.map_file = doc["map"].as<std::string>();
    if (s.map_file.is_relative()) s.map_file = path.parent_path() / s.map_file;

    const YAML::Node places = doc["places"];
    if (!places || !places.IsSequence() || places.size() == 0) throw KeyError{"places", "expected a non-empty list"};
    for (std::size_t i = 0; i < places.size(); ++i) {
      const std::string where = "places[" + std::to_string(i) + "]";
      only_keys(places[i], where, {"event", "x", "y", "radius"});
      Place p{plain_name(places[i], "event", where),
              {number(places[i], "x", where, std::nullopt), number(places[i], "y", where, std::nullopt)},
              number(places[i], "radius", where, 1.0)};
      if (!(p.radius > 0.0)) throw KeyError{where + ".radius", "must be > 0"};
      if (s.place(p.event)) throw KeyError{where + ".event", "'" + p.event + "' is listed twice"};
      s.places.push_back(p);
    }

    const YAML::Node task = doc["task"];
    if (!task || !task.IsSequence() || task.size() == 0) throw KeyError{"task", "expected a non-empty list of Events"};
    for (std::size_t i = 0; i < task.size(); ++i) {
      const auto e = task[i].as<std::string>("");
      if (!s.place(e)) throw KeyError{"task[" + std::to_string(i) + "]", "'" + e + "' is not an event of any Place"};
      s.task.push_back(e);
    }
    s.start_event = plain_name(doc, "start_event", "", s.task.back(), true);
    check_start_event(s.start_event, s.task, "start_event");

    const YAML::Node robots = doc["robots"];
    if (!robots || !robots.IsSequence() || robots.size() == 0) throw KeyError{"robots", "expected a non-empty list"};
    std::set<std::string> names;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::string where = "robots[" + std::to_string(i) + "]";
      only_keys(robots[i], where,
                {"name", "x", "y", "theta", "start", "start_event", "drift_deg_per_min", "wheel_scale",
                 "odometry_noise"});
      ScenarioRobot r;
      r.name = plain_name(robots[i], "name", where);
      if (!names.insert(r.name).second) throw KeyError{where + ".name", "'" + r.name + "' is listed twice"};
      r.pose = {{number(robots[i], "x", where, std::nullopt), number(robots[i], "y", where, std::nullopt)},
                number(robots[i], "theta", where, 0.0)};
      r.start = number(robots[i], "start", where, 0.0);
      if (r.start < 0.0) throw KeyError{where + ".start", "must be >= 0"};
      r.start_event = plain_name(robots[i], "start_event", where, s.start_event, true);
      check_start_event(r.start_event, s.task, where + ".start_event");
      // A heading drift beyond a turn a minute is no odometry; 1e300 would be accepted and run.
      r.odometry.drift_deg_per_min = bounded(robots[i], "drift_deg_per_min", where, 0.0, -360.0, 360.0);
      r.odometry.wheel_scale = number(robots[i], "wheel_scale", where, 0.0);
      if (std::abs(r.odometry.wheel_scale) > 0.1) throw KeyError{where + ".wheel_scale", "must be within +-0.1"};
      r.odometry.noise = number(robots[i], "odometry_noise", where, 0.005);
      if (r.odometry.noise < 0.0 || r.odometry.noise > 0.2) throw KeyError{where + ".odometry_noise", "must be in [0, 0.2]"};
      s.robots.push_back(r);
    }
  } catch (const KeyError& e) {
    return fail(e.field, e.message);
  } catch (const YAML::Exception& e) {
    return fail("", std::string("malformed: ") + e.what());
  }

  auto map = load_map(s.map_file);
  if (!map) {
    auto err = map.error();
    err.code.message = "map '" + err.code.file + "'" + (err.code.field.empty() ? "" : " field '" + err.code.field + "'") +
                       ": " + err.code.message;
    err.code.file = path.string();
    err.code.field = "map";
    return err;
  }
  s.map = std::move(map).value();
  const DistanceField field(s.map);
  for (std::size_t i = 0; i < s.places.size(); ++i)
    if (field.clearance(s.places[i].position) < body.radius)
      return fail("places[" + std::to_string(i) + "]", "'" + s.places[i].event + "' is inside a wall or off the map");
  for (std::size_t i = 0; i < s.robots.size(); ++i)
    if (field.clearance(s.robots[i].pose.position) < body.radius)
      return fail("robots[" + std::to_string(i) + "]", "'" + s.robots[i].name + "' starts inside a wall or off the map");
  return s;
}

}  // namespace lost::sim
