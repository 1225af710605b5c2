#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <stdexcept>
#include <filesystem>

#include "lost/sim/scenario.hpp"
#include "lost/team/bus.hpp"
#include "lost/team/parallel_for.hpp"
#include "lost/team/team.hpp"

using namespace lost;

namespace {
const std::filesystem::path kDeploy = LOST_DEPLOY_DIR;

struct Office {
  sim::Scenario scenario = sim::load_scenario(kDeploy / "scenarios/office.yaml").value();
};
}  // namespace

TEST(TeamRobots, FirstNThenCopiesAtTheLastPoseWithAlternatingDrift) {
  Office o;
  const auto two = team::team_robots(o.scenario, 2, std::nullopt);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].name, "bug");
  const auto seven = team::team_robots(o.scenario, 7, std::nullopt);
  ASSERT_EQ(seven.size(), 7u);
  EXPECT_EQ(seven[4].name, "robot5");
  EXPECT_DOUBLE_EQ(seven[4].start, seven[3].start + 30.0);
  EXPECT_DOUBLE_EQ(seven[5].start, seven[4].start + 30.0);
  EXPECT_EQ(seven[4].pose.position, o.scenario.robots.back().pose.position);
  // Magnitudes cycle through the listed robots (|0.35|, |-1.0|, ...), signs alternate.
  EXPECT_DOUBLE_EQ(seven[4].odometry.drift_deg_per_min, 0.35);
  EXPECT_DOUBLE_EQ(seven[5].odometry.drift_deg_per_min, -1.0);
  EXPECT_DOUBLE_EQ(seven[6].odometry.drift_deg_per_min, 2.0);
}

TEST(TeamRobots, DriftOverrideKeepsEachSign) {
  Office o;
  const auto robots = team::team_robots(o.scenario, 4, 10.0);
  EXPECT_DOUBLE_EQ(robots[0].odometry.drift_deg_per_min, 10.0);
  EXPECT_DOUBLE_EQ(robots[1].odometry.drift_deg_per_min, -10.0);   // bug turns the other way
}

TEST(LossyBroadcast, DeliversAfterLatencyToOthersOnly) {
  team::LossyBroadcast bus(0.02, 0.0, 1);
  const auto a = bus.join(), b = bus.join(), c = bus.join();
  bus.send(a, core::TrailPacket{"a", 1, 0.0, {}, {}}, 10.0);
  EXPECT_TRUE(bus.deliver(b, 10.01).empty());   // not yet
  ASSERT_EQ(bus.deliver(b, 10.02).size(), 1u);
  EXPECT_EQ(bus.deliver(c, 10.1).at(0)->robot, "a");
  EXPECT_TRUE(bus.deliver(a, 10.1).empty());    // never to the sender
  EXPECT_TRUE(bus.deliver(b, 10.2).empty());    // once
}

TEST(LossyBroadcast, AReceiverHearsOnlyWhatIsSentWhileItListens) {
  team::LossyBroadcast bus(0.0, 0.0, 1);
  const auto a = bus.join(), b = bus.join();
  bus.set_listening(b, false);
  bus.send(a, core::TrailPacket{"a", 1, 0.0, {}, {}}, 0.0);
  EXPECT_TRUE(bus.deliver(b, 1.0).empty());
  bus.set_listening(b, true);
  EXPECT_TRUE(bus.deliver(b, 1.0).empty());   // sent before it listened
  bus.send(a, core::TrailPacket{"a", 2, 0.0, {}, {}}, 1.0);
  bus.send(a, core::TrailPacket{"a", 3, 0.0, {}, {}}, 1.0);
  const auto& got = bus.deliver(b, 1.0);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0]->seq, 2u);
  EXPECT_EQ(got[1]->seq, 3u);
  const auto c = bus.join();   // joins listening: hears from now on
  bus.send(a, core::TrailPacket{"a", 4, 0.0, {}, {}}, 2.0);
  ASSERT_EQ(bus.deliver(c, 2.0).size(), 1u);
  EXPECT_EQ(bus.deliver(b, 2.0).at(0)->seq, 4u);
  EXPECT_EQ(bus.delivered(), 4u);
}

TEST(LossyBroadcast, LosesAboutPIndependentlyPerReceiver) {
  team::LossyBroadcast bus(0.0, 0.3, 7);
  const auto a = bus.join();
  bus.join();
  bus.join();
  for (int i = 0; i < 10'000; ++i) bus.send(a, core::TrailPacket{"a", 0, 0.0, {}, {}}, 0.0);
  const double lost_share = static_cast<double>(bus.lost()) / 20'000.0;
  EXPECT_NEAR(lost_share, 0.3, 0.02);
}

TEST(LoneRobot, AnHourInTheOfficeWithoutCollisionOrBeingStuck) {
  // One robot explores office.yaml alone for a simulated hour: it never
  // touches a wall and never stays within 0.5 m of one spot for more than 30 s.
  Office o;
  team::TeamOptions options;
  options.robots = 1;
  options.duration_s = 3600.0;
  options.path_sample_s = 1.0;
  team::Team team(o.scenario, options);
  while (!team.done()) team.step();
  EXPECT_EQ(team.contacts(), 0u);
  const auto& path = team.paths().at(0);
  ASSERT_GE(path.size(), 3590u);
  double longest_still = 0.0;
  for (std::size_t i = 0; i + 31 < path.size(); ++i) {
    std::size_t j = i;
    while (j + 1 < path.size() && (path[j + 1] - path[i]).norm() < 0.5) ++j;
    longest_still = std::max(longest_still, static_cast<double>(j - i));
  }
  EXPECT_LE(longest_still, 30.0);
  EXPECT_GT(team.lives().at(0).distance_m, 0.15 * 3600.0);   // it kept moving, at well over half cruise speed
}

TEST(DriftCalibration, EachRobotLearnsItsOwnHeadingDrift) {
  // The paper's four robots for two hours: every robot that has shuttled a few
  // times estimates its systematic drift from its Place revisits, sign
  // included (Bug turns the other way), to within 0.3 deg/min.
  Office o;
  team::TeamOptions options;
  options.duration_s = 7200.0;
  options.compass.enabled = false;   // with it the compass takes the drift out (below)
  team::Team team(o.scenario, options);
  while (!team.done()) team.step();
  int calibrated = 0;
  for (std::size_t i = 0; i < team.robots().size(); ++i) {
    const core::Agent* agent = team.agent(i);
    if (agent->counters().drift_updates < 4) continue;
    const double estimate_deg_per_min = core::rad_to_deg(agent->drift_estimate()) * 60.0;
    EXPECT_NEAR(estimate_deg_per_min, team.robots()[i].odometry.drift_deg_per_min, 0.3) << team.robots()[i].name;
    ++calibrated;
  }
  EXPECT_GE(calibrated, 2);
}

TEST(WallCompass, HoldsEachRobotsHeadingAndMeasuresItsDrift) {
  // The paper's four robots for an hour in the office, whose walls are square:
  // the compass holds every robot's heading within a degree and a half of the
  // truth (its frame starts on the true pose) and its rate comes within 0.3
  // deg/min of the robot's drift, sign included.
  Office o;
  team::TeamOptions options;
  options.duration_s = 3600.0;
  options.compass.enabled = true;
  team::Team team(o.scenario, options);
  double worst_deg = 0.0;
  std::vector<std::optional<core::Pose2>> sensed(team.robots().size());
  for (int k = 0; !team.done(); ++k) {
    for (std::size_t i = 0; i < sensed.size(); ++i) sensed[i] = team.true_pose(i);   // where this step senses
    team.step();
    if (k % 50 != 0) continue;
    for (std::size_t i = 0; i < sensed.size(); ++i) {
      const core::Agent* agent = team.agent(i);
      if (agent == nullptr || !sensed[i]) continue;
      const double error = core::wrap_angle(sensed[i]->theta - team.robots()[i].pose.theta - agent->pose().theta);
      worst_deg = std::max(worst_deg, std::abs(core::rad_to_deg(error)));
    }
  }
  std::printf("worst heading error over the hour: %.2f deg\n", worst_deg);
  EXPECT_LT(worst_deg, 1.5);
  for (std::size_t i = 0; i < team.robots().size(); ++i) {
    ASSERT_TRUE(team.agent(i)->compass_direction()) << team.robots()[i].name;
    std::printf("%s: drift %.2f deg/min, compass rate %.3f\n", team.robots()[i].name.c_str(),
                team.robots()[i].odometry.drift_deg_per_min, core::rad_to_deg(team.agent(i)->drift_estimate()) * 60.0);
    EXPECT_NEAR(core::rad_to_deg(team.agent(i)->drift_estimate()) * 60.0, team.robots()[i].odometry.drift_deg_per_min, 0.3)
        << team.robots()[i].name;
  }
}

TEST(DriftCalibration, OffMeansNoCorrection) {
  Office o;
  team::TeamOptions options;
  options.duration_s = 1200.0;
  options.lost.calibrate_drift = false;
  options.compass.enabled = false;
  team::Team team(o.scenario, options);
  while (!team.done()) team.step();
  for (std::size_t i = 0; i < team.robots().size(); ++i) EXPECT_EQ(team.agent(i)->drift_estimate(), 0.0);
}

TEST(Policies, UnderStrongDriftNoneFallsBehindLost) {
  // 2 deg/min on every robot for three simulated hours, two seeds each. The
  // earlier system (copy as-is) loses the trail as the frames rotate apart;
  // LOST keeps it, and its lead grows once drift calibration has converged
  // (hour 3 of bench/drift_sweep.sh). Measured: 392 trips (optimistic) against
  // 58 (none) over both seeds; the test asks for 1.5 x none + 10. (Before the
  // loop-closure drift fit, 169 against 72.)
  Office o;
  auto trips = [&](core::MergePolicy policy, std::uint64_t seed) {
    team::TeamOptions options;
    options.duration_s = 3 * 3600.0;
    options.drift_deg_per_min = 2.0;
    options.seed = seed;
    options.lost.policy = policy;
    options.compass.enabled = false;   // what LOST's frame corrections do alone
    team::Team team(o.scenario, options);
    while (!team.done()) team.step();
    return team.trips().size();
  };
  const std::size_t lost = trips(core::MergePolicy::optimistic, 1) + trips(core::MergePolicy::optimistic, 2);
  const std::size_t none = trips(core::MergePolicy::none, 1) + trips(core::MergePolicy::none, 2);
  std::printf("2 deg/min, 3 h, seeds 1+2: optimistic %zu trips, none %zu trips\n", lost, none);
  EXPECT_GT(lost, none + none / 2 + 10);
}

TEST(ParallelFor, CallsEveryIndexOnceForAnyThreadCountAndRunsAgain) {
  for (std::size_t threads : {1u, 2u, 3u, 8u}) {
    team::ParallelFor pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (std::size_t n : {0u, 1u, 2u, 7u, 1000u}) {
      for (int round = 0; round < 20; ++round) {   // a pool serves one run after another, as a team's steps
        std::vector<int> calls(n, 0);
        pool.run(n, [&](std::size_t i) { ++calls[i]; });
        EXPECT_EQ(std::count(calls.begin(), calls.end(), 1), static_cast<std::ptrdiff_t>(n)) << threads << " " << n;
      }
    }
  }
}

TEST(ParallelFor, AFailingCallIsRethrownOnceAllHaveEnded) {
  team::ParallelFor pool(2);
  std::atomic<int> done{0};
  EXPECT_THROW(pool.run(100, [&](std::size_t i) {
                 if (i == 37) throw std::runtime_error("robot 37");
                 ++done;
               }),
               std::runtime_error);
  EXPECT_EQ(done.load(), 99);
  pool.run(3, [&](std::size_t) { ++done; });   // and the pool still works
  EXPECT_EQ(done.load(), 102);
}

// Robots that start at once and brush past each other: the threads share out
// the robots' sensing and thinking, and the run is the same to the byte.
TEST(Team, TheSameRunForAnyThreadCount) {
  Office o;
  auto run = [&](std::size_t threads) {
    team::TeamOptions options;
    options.robots = 12;
    options.duration_s = 600.0;
    options.loss = 0.2;
    options.threads = threads;
    team::Team team(o.scenario, options);
    while (!team.done()) team.step();
    std::string out;
    for (const auto& c : team.crumbs())
      out += std::to_string(c.robot) + " " + std::to_string(c.t_s) + " " + std::to_string(c.own.x()) + " " +
             std::to_string(c.truth.y()) + "\n";
    for (const auto& t : team.trips()) out += t.robot + " " + std::to_string(t.end_s) + "\n";
    return std::make_pair(out, team.bus().delivered());
  };
  const auto one = run(1);
  EXPECT_GT(one.first.size(), 1000u);
  EXPECT_EQ(run(2), one);
  EXPECT_EQ(run(3), one);
}
