// lost-rosbot: one simulated robot of a scenario as a ROS 2 base, so that
// anyone can try lost-agent's ROS 2 driver without hardware.
//   lost-rosbot --scenario FILE --robot NAME [--namespace /NAME] [--ros-domain N] [--time-scale X]
//               [--stamped] [--laser FOV_DEG:BEAMS] [--profiles FILE] [--participant-profile NAME]
// SIGINT and SIGTERM stop it cleanly.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "lost/common/cli.hpp"
#include "lost/common/log.hpp"
#include "lost/common/process.hpp"
#include "lost/rosbot/rosbot.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lost-rosbot: one robot of a scenario, simulated, as a ROS 2 base (odom, scan, cmd_vel, clock)"};
  lost::rosbot::RosBotConfig c;
  std::string laser = "180:361", log_level = "info";
  app.add_option("--scenario", c.scenario, "scenario YAML")->required()->check(CLI::ExistingFile);
  app.add_option("--robot", c.robot, "which robot of the scenario")->required();
  app.add_option("--namespace", c.ns, "ROS namespace (default /ROBOT)");
  app.add_option("--ros-domain", c.ros_domain, "ROS_DOMAIN_ID")->check(CLI::Range(0, 232))->envname("ROS_DOMAIN_ID");
  app.add_option("--time-scale", c.time_scale, "sim time per wall time (default 1)")->check(CLI::Range(0.01, 1000.0));
  app.add_flag("--stamped", c.stamped, "read geometry_msgs/TwistStamped on cmd_vel (Jazzy), not Twist");
  app.add_option("--laser", laser, "field of view in degrees and beam count, e.g. 270:720 (default 180:361)");
  app.add_option("--seed", c.seed, "seed of the odometry and laser noise (default 1)");
  app.add_option("--profiles", c.profiles_file, "Fast DDS XML profiles")->check(CLI::ExistingFile);
  app.add_option("--participant-profile", c.participant_profile, "participant profile (default ros2_participant)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error");
  if (const auto exit_code = lost::common::parse_command_line(app, argc, argv, "lost-rosbot")) return *exit_code;
  double fov = 0.0;
  int beams = 0;
  char end = 0;
  if (std::sscanf(laser.c_str(), "%lf:%d%c", &fov, &beams, &end) != 2 || !(fov >= 10.0 && fov <= 360.0) || beams < 2 ||
      beams > 4000)
    return lost::common::usage_error("lost-rosbot", "--laser: '" + laser + "' is not FOV_DEG:BEAMS (10-360 degrees, 2-4000 beams)");
  c.laser_fov_deg = fov;
  c.laser_beams = beams;
  const auto level = lost::common::parse_log_level(log_level);
  if (!level) return lost::common::usage_error("lost-rosbot", "--log-level: '" + log_level + "' is not a log level");
  lost::common::setup_logging("lost-rosbot/" + c.robot, *level);
  const sigset_t stop_signals = lost::common::block_stop_signals();
  lost::common::log_terminate();
  try {
    lost::rosbot::RosBot bot(c);
    lost::common::run_until_stop_signal(stop_signals, [&] { bot.run(); }, [&] { bot.stop(); });
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
