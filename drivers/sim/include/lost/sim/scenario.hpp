#pragma once
// Scenario files: the map, the ground-truth Places, the task cycle and the
// robots. Every key, with its default (README "Scenario files"):
//
//   map:          required; ROS map_server YAML, relative to this file
//   places:       required; list of {event (required), x, y (required, m), radius (1.0 m)}
//   task:         required; list of Events, each one a Place's event
//   start_event:  the Event every robot has just experienced at start (default: task's last);
//                 "" means the robots know none (switched on where they stand)
//   robots:       required, non-empty; list of
//                 {name (required, unique), x, y (required, m), theta (0 rad), start (0 s),
//                  start_event (the scenario's; "" for none), drift_deg_per_min (0, within +-360),
//                  wheel_scale (0), odometry_noise (0.005)}
//   lost:, controller:, reading:, compass:   optional; the team's parameters for this building, as in
//                 an agent config (params_yaml.hpp); lost-sim runs with them, its
//                 --policy overriding lost.policy
//
// Unknown keys, a task Event no Place has, poses or Places inside walls,
// duplicate names and the like are errors that name the key.
#include <filesystem>
#include <string>
#include <vector>

#include "lost/core/agent.hpp"
#include "lost/core/expected.hpp"
#include "lost/sim/map.hpp"
#include "lost/sim/world.hpp"

namespace lost::sim {

struct ScenarioRobot {
  std::string name;
  core::Pose2 pose;          // start pose, map frame
  double start = 0.0;        // s of simulated time
  std::string start_event;   // the Event it has just experienced at start; "" for none
  OdometryError odometry;
};

struct Scenario {
  std::filesystem::path file;
  std::filesystem::path map_file;
  OccupancyMap map;
  std::vector<Place> places;
  std::vector<std::string> task;
  std::string start_event;   // the robots' default; each robot's own is in ScenarioRobot
  std::vector<ScenarioRobot> robots;
  core::LostParams lost{};
  core::ControllerParams controller{};
  core::ReadingParams reading{};
  core::CompassParams compass{};

  const Place* place(const std::string& event) const;
};

core::Expected<Scenario, FileError> load_scenario(const std::filesystem::path& path,
                                                  const BodyParams& body = {});

}  // namespace lost::sim
