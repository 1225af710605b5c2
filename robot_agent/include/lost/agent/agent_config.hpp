#pragma once
// The agent config file (YAML). Every key, with its default:
//
//   name: bug                    required; the robot's name: 1-32 letters, digits, '_', '-', '.'
//   state_dir: ""                where the next trip index survives a restart (<state_dir>/<name>.trip),
//                                relative to this file; empty: none, so a restarted agent numbers
//                                its trips from 0 again and lost-monitor keeps only the first of each
//   team: lost                   the DDS partition; teams on one network stay apart
//   domain: 0                    DDS domain id, 0-232
//   task: [source, home]         the cycle of goal Events (sim: default the scenario's; else this)
//   start_event: home            the Event the robot has just experienced where it starts (default:
//                                the task's last; sim: the scenario's); "" for none
//   driver:
//     kind: sim                  sim (a body of a scenario's world) or ros2 (a ROS 2 base over DDS)
//     scenario: FILE             sim: required; relative to this file
//     robot: NAME                sim: which robot of the scenario this body is (default: name)
//     time_scale: 1.0            sim: robot time runs this many times faster than wall time (0.01-1000)
//     epoch: 0                   sim: shared wall-clock epoch (s since 1970) of the team's clock; 0 = now
//     ros_domain: 0              ros2: ROS_DOMAIN_ID of the robot's ROS 2 graph (0-232); may differ from `domain`
//     namespace: ""              ros2: ROS namespace of the base, "/tanis"; "" for none
//     cmd_vel: cmd_vel           ros2: topic names, relative to the namespace
//     stamped: false             ros2: geometry_msgs/TwistStamped on cmd_vel instead of Twist
//     odom: odom                 ros2: nav_msgs/Odometry
//     scan: scan                 ros2: sensor_msgs/LaserScan
//     events: lost/event         ros2: std_msgs/String task Events
//     use_sim_time: false        ros2: the clock is rt/clock (rosgraph_msgs/Clock)
//     stale_after_s: 0.5         ros2: odometry or scans older than this (host time) stop the base, 0.05-60
//     max_speed_m_s: 0.5         ros2: the base's limits (0.01-10, 0.01-20); the controller's
//     max_turn_rad_s: 1.5        ros2:   cruise speed and turn rate are held within them
//   lost:                        core::LostParams (core/params.hpp says what each does)
//     crumb_period_s: 4          S, 0.1-3600
//     decay_s: 720               a, 1-86400 (the paper's 240 s suits only short trips)
//     read_radius_m: 1.5         r, 0.1-100
//     min_move_m: 0.2            odometric travel since the last crumb that counts as moving, 0-100
//     crumb_per_event: false     one crumb per known Event, not only the last
//     policy: optimistic         optimistic, pessimistic or none
//     reanchor: true
//     calibrate_drift: true
//     recalibrate_path: true
//     place_mean_visits: 10      1-1000 (1: the last visit of a Place wins)
//     drift_from_team: true
//     explore_by_team_goal: false
//     explore_to_team_trail: true
//     max_drift_deg_per_min: 20  drift estimates beyond this are ignored, 0.01-360
//     max_trail_crumbs: 4000000  bound on the Trail, 1000-8388607
//   controller:                  core::ControllerParams, every member by its name (angles as NAME_deg,
//                                in degrees); each key optional, with its range: see docs/agent.md
//   reading:                     core::ReadingParams, every member by its name; see docs/agent.md
//   dds:
//     profiles: ../dds/profiles.xml   QoS profiles, relative to this file (default:
//                                FASTRTPS_DEFAULT_PROFILES_FILE, else the source tree's beside a build
//                                tree's binary, else the installed one: dds::find_profiles)
//     participant_profile: lost_participant
//     discovery_server: ""       IPV4:PORT of a Fast DDS discovery server (fastdds discovery -i 0), or a
//                                ';'-separated list whose positions are the servers' ids (lost/dds/discovery_servers.hpp);
//                                empty: the profile's discovery (multicast by default)
//     ros2_participant_profile: ros2_participant   the ROS 2 graph's participant (driver kind ros2)
//     interfaces: []             the only network interfaces the team's traffic uses, by name (wlan0)
//                                or IPv4 address (192.168.1.5); UDPv4 on them replaces the profile's
//                                transports. Empty: the profile's (every interface for lost_participant)
//     operators: [lost-ctl, operator]   whose task Events (lost/event) the agent takes: the names
//                                their writers publish as (lost-ctl's without security, its enclave's
//                                with it). An Event from any other writer is rejected as not_an_operator
//     security:                  DDS Security (deploy/lost-keys; docs/deployment.md); absent: off
//       keystore: ""             a lost-keys keystore, relative to this file
//       enclave: ""              its enclave for this agent (default: the robot's name); a missing,
//                                unreadable, expired or badly signed file stops the agent (exit 2)
//   log: {level: info}           trace, debug, info, warn, error, critical, off
//   max_trails_per_s: 2          per sender, in robot time: beyond this a sender is throttled
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lost/core/agent.hpp"
#include "lost/core/expected.hpp"
#include "lost/ros2/ros2_params.hpp"
#include "lost/sim/map.hpp"

namespace lost::agent {

struct AgentFileConfig {
  std::filesystem::path file;
  std::string name;
  std::string team = "lost";
  int domain = 0;
  std::string driver_kind = "sim";
  std::filesystem::path scenario;
  std::string robot;
  double time_scale = 1.0;
  double epoch = 0.0;
  ros2::Ros2Params ros2{};
  std::optional<std::vector<std::string>> task;   // given in the file; else the scenario's (sim) or {source, home}
  std::optional<std::string> start_event;
  core::LostParams lost{};
  core::ControllerParams controller{};
  core::ReadingParams reading{};
  core::CompassParams compass{};
  std::filesystem::path profiles;
  std::string profiles_from = "dds.profiles";   // why that file: the key, or dds::find_profiles's lookup
  std::string participant_profile = "lost_participant";
  std::string ros2_participant_profile = "ros2_participant";
  std::string discovery_server;
  std::vector<std::string> interfaces;   // dds.interfaces: names or IPv4 addresses; empty: all
  std::vector<std::string> operators = {"lost-ctl", "operator"};   // dds.operators
  std::filesystem::path security_enclave;   // dds.security: KEYSTORE/enclaves/ENCLAVE; empty: no security
  std::string log_level = "info";
  double max_trails_per_s = 2.0;
  std::filesystem::path state_dir;
};

// Command-line values that override the file.
struct Overrides {
  std::optional<std::string> name;
  std::optional<int> domain;
  std::optional<std::string> log_level;
  // An enclave's files in one folder, e.g. systemd's credentials (%d, from
  // LoadCredential=): DDS Security from there, in place of dds.security.
  std::optional<std::filesystem::path> enclave_dir;
};

core::Expected<AgentFileConfig, sim::FileError> load_agent_config(const std::filesystem::path& path,
                                                                  const Overrides& overrides = {});

}  // namespace lost::agent
