#pragma once
// lost-sim --trace ROBOT[,ROBOT]: per traced robot and per second of robot
// time, one JSON line of what it believed and did, beside where it truly was,
// so that a user can see why a robot circles a room:
//
//   {"t":12,"robot":"bug","true":{"x":..,"y":..,"theta":..},"believed":{..},
//    "state":"follow","goal":"source","last_event":"home" or null,"last_event_t":0.0,
//    "hint":{"d":..,"x":..,"y":..,"distance":..,"from":"tanis"} or null,
//    "why":{"reading":"hint","goal_from":"own_place"},
//    "goal_estimate":{"x":..,"y":..} or null,"drift_deg_per_min":..,"compass_deg":.. or null,"crumbs":N}
//
// state is the controller's (explore: no hint, heading for goal_estimate when
// there is one; follow: steering for the hint; turn; panic); believed, hint
// and goal_estimate are in the robot's own odometric frame, true in the map's.
// hint.from is the robot that dropped the crumb (the robot itself for its own).
// why.reading is core::ReadReason (why there is a hint or none: nothing in
// reach, nothing better than reached, the trail set aside and why);
// why.goal_from is core::GoalSource (own_place, team_goal, team_trail, none).
// drift_deg_per_min is the drift estimate taken out of the heading (the
// compass's once it holds the heading, core/compass.hpp); compass_deg the
// building's direction it holds it to, in the robot's frame.
//
// Use: Trace trace(path, indices); after each Team::step(), trace.sample(team).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lost/team/team.hpp"

namespace lost::team {

// One trace line (no newline) for robot `name` at robot time t.
std::string trace_line(double t, const std::string& name, const core::Pose2& truth, const core::Agent& agent);

class Trace {
 public:
  // Throws std::runtime_error naming the file when it cannot be written.
  Trace(const std::filesystem::path& path, std::vector<std::size_t> robots);
  // Writes the lines of every whole second that the team's clock has passed.
  void sample(const Team& team);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::vector<std::size_t> robots_;
  double next_s_ = 0.0;
};

}  // namespace lost::team
