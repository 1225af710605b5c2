#pragma once
// A whole team in one process: N core Agents, N simulated bodies in one World,
// and the lossy in-memory broadcast between them. The host calls step() once
// per control period (10 Hz of simulated time) until done(). With
// TeamOptions::threads > 1, step() runs the robots' sensing and Agents on
// that many threads; everything else stays on the caller's.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lost/core/agent.hpp"
#include "lost/report/report.hpp"
#include "lost/sim/scenario.hpp"
#include "lost/sim/sim_driver.hpp"
#include "lost/sim/world.hpp"
#include "lost/team/bus.hpp"
#include "lost/team/parallel_for.hpp"

namespace lost::team {

struct TeamOptions {
  std::size_t robots = 0;                    // 0: the scenario's robots
  double duration_s = 3 * 3600.0;
  std::uint64_t seed = 1;
  std::optional<double> drift_deg_per_min;   // every robot's drift magnitude, keeping its sign
  double loss = 0.0;                         // per receiver
  double latency_s = 0.02;
  double control_period_s = 0.1;
  double path_sample_s = 2.0;                // ground-truth path samples kept for map.svg
  core::LostParams lost{};                   // policy lives here
  core::ControllerParams controller{};
  core::ReadingParams reading{};
  core::CompassParams compass{};
  std::size_t threads = 1;                   // the robots' sensing and thinking in parallel; outputs are the same for any count
};

// --robots N: the first N robots of the scenario; beyond those, robots at the
// last listed start pose, each starting 30 s after the previous, with drift
// magnitudes cycled from the listed robots and alternating signs.
// --drift X then sets every magnitude to X, keeping each sign.
std::vector<sim::ScenarioRobot> team_robots(const sim::Scenario& scenario, std::size_t n,
                                            std::optional<double> drift_deg_per_min);

// One crumb as dropped, in the robot's frame and in ground truth.
struct CrumbRecord {
  std::size_t robot;
  double t_s;
  std::string event;
  double d;
  core::Vec2 own, truth;
};

class Team {
 public:
  Team(const sim::Scenario& scenario, const TeamOptions& options);

  void step();
  bool done() const { return world_.time() >= options_.duration_s - 1e-9; }
  double time() const { return world_.time(); }

  const std::vector<sim::ScenarioRobot>& robots() const { return specs_; }
  const std::vector<report::TripRow>& trips() const { return trips_; }
  const std::vector<CrumbRecord>& crumbs() const { return crumbs_; }
  // Ground-truth paths, sampled every path_sample_s.
  const std::vector<std::vector<core::Vec2>>& paths() const { return paths_; }
  // Per robot: when it ran and how far it went.
  std::vector<report::RobotLife> lives() const;
  // Rejected trails by reason, summed over the team.
  core::RejectCounts rejected() const;
  std::uint64_t contacts() const;
  const sim::World& world() const { return world_; }
  const LossyBroadcast& bus() const { return bus_; }
  // The Agent of robot i, once it has started.
  const core::Agent* agent(std::size_t i) const { return members_[i].agent.get(); }
  // Robot i's ground-truth pose, once its body is in the world.
  std::optional<core::Pose2> true_pose(std::size_t i) const {
    return members_[i].body ? std::optional<core::Pose2>(world_.true_pose(*members_[i].body)) : std::nullopt;
  }

 private:
  struct Member {
    std::optional<sim::BodyId> body;
    std::unique_ptr<sim::SimDriver> driver;
    std::unique_ptr<core::Agent> agent;
    std::size_t inbox = 0;
    double started_s = 0.0;
    double next_sample_s = 0.0;
    core::StepOutput out;   // this step's, from the parallel part to the serial one
    bool joining = false;   // started in this step: not yet listening
  };
  void try_start(std::size_t i);

  const sim::Scenario& scenario_;
  TeamOptions options_;
  std::vector<sim::ScenarioRobot> specs_;
  sim::World world_;
  LossyBroadcast bus_;
  std::vector<Member> members_;
  std::vector<report::TripRow> trips_;
  std::vector<CrumbRecord> crumbs_;
  std::vector<std::vector<core::Vec2>> paths_;
  ParallelFor pool_;
};

}  // namespace lost::team
