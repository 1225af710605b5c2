// The controller behind real lasers: each layout is simulated, handed over as
// a ROS 2 LaserScan would be (REP 117 ranges, the laser's own start angle and
// beam count, invalid beams), adapted by the ROS 2 driver's scan adapter, and
// must drive as the simulator's own 180-degree laser does.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "lost/core/controller.hpp"
#include "lost/core/trail.hpp"
#include "lost/ros2/scan_adapter.hpp"
#include "lost/sim/world.hpp"
#include "../sim/scene.hpp"

using namespace lost;
using core::Vec2;
constexpr double kPi = std::numbers::pi;

namespace {
struct LaserLayout {
  const char* name;
  double fov_deg;
  int beams;          // as the World casts them, both ends included
  bool lds_order;     // re-published as a TurtleBot 3 LDS: 360 beams from 0 degrees, 0 for no measurement
};

// One body driven by the controller through a laser of `layout`.
struct RealLaserDrive {
  LaserLayout layout;
  sim::World world;
  sim::BodyId body;
  core::Controller controller{core::ControllerParams{}, 11};
  core::Trail trail{1.5, 1e9, 10'000};
  std::vector<float> cast, published;
  drivers::LaserScan adapted;
  std::mt19937 rng{5};
  double max_x = -1e9, max_y = -1e9, min_y = 1e9;

  static sim::LaserParams laser(const LaserLayout& l) {
    sim::LaserParams p;
    p.fov = l.fov_deg * kPi / 180.0;
    p.beams = l.beams;
    p.range_max = 12.0;   // a real laser reaches further than the controller's 8 m
    return p;
  }
  RealLaserDrive(LaserLayout l, sim::OccupancyMap map, core::Pose2 start)
      : layout(l), world(std::move(map), {}, sim::BodyParams{}, laser(l), 3),
        body(*world.add_body(start, sim::OdometryError{0.0, 0.0, 0.0})) {}

  ros2::RawScan publish() {
    world.scan(body, cast);
    const double range_max = world.laser_params().range_max;
    std::bernoulli_distribution dropout(0.02);
    if (!layout.lds_order) {
      published.assign(cast.begin(), cast.end());
      for (float& r : published) {
        if (r >= range_max) r = std::numeric_limits<float>::infinity();
        if (dropout(rng)) r = std::numeric_limits<float>::quiet_NaN();
      }
      return ros2::RawScan{world.laser_angle_min(), world.laser_increment(), 0.1, range_max, published};
    }
    // The World casts -180..180 in 361 beams; an LDS reports 0..359 in 360, 0 where it measured nothing.
    published.resize(360);
    for (int i = 0; i < 360; ++i) {
      float r = cast[static_cast<std::size_t>((i + 180) % 360)];
      published[static_cast<std::size_t>(i)] = r >= range_max || dropout(rng) ? 0.0f : r;
    }
    return ros2::RawScan{0.0, 2 * kPi / 360, 0.12, range_max, published};
  }

  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds * 10); ++i) {
      const core::Pose2& pose = world.true_pose(body);
      ASSERT_FALSE(ros2::adapt_scan(publish(), adapted));
      core::ControlInput in;
      in.now = 0.1 * i;
      in.heading = pose.theta;
      in.speed = world.true_speed(body);
      in.scan = adapted.view();
      if (auto hint = trail.best_crumb_near(0, pose.position, 1.5)) {
        in.hint_heading = hint->heading;
        in.hint_distance = hint->distance;
      }
      const auto cmd = controller.step(in);
      world.command(body, cmd.v, cmd.omega);
      world.step(0.1);
      max_x = std::max(max_x, pose.position.x());
      max_y = std::max(max_y, pose.position.y());
      min_y = std::min(min_y, pose.position.y());
    }
  }
};

const LaserLayout kLayouts[] = {{"SICK 180/361", 180.0, 361, false},
                                {"Hokuyo 270/721", 270.0, 721, false},
                                {"TurtleBot 3 LDS 360/360", 360.0, 361, true}};
}  // namespace

TEST(RealLasers, FollowACorridorRoundACornerToItsEnd) {
  for (const LaserLayout& l : kLayouts) {
    RealLaserDrive drive(l, sim::test::carve(13.0, 15.0, {{0.5, 1.0, 12.0, 3.0}, {10.0, 1.0, 12.0, 14.0}}),
                         core::Pose2{{2.0, 2.0}, 0.0});
    drive.run(90.0);
    EXPECT_GT(drive.max_y, 12.5) << l.name << ": did not reach the end of the north arm";
    EXPECT_EQ(drive.world.contacts(drive.body), 0u) << l.name;
  }
}

TEST(RealLasers, TakeTheBranchTheHintPointsTo) {
  for (const LaserLayout& l : kLayouts) {
    for (const bool north : {true, false}) {
      RealLaserDrive drive(l, sim::test::carve(15.0, 21.0, {{0.5, 9.0, 12.0, 11.0}, {12.0, 0.5, 14.0, 20.5}}),
                           core::Pose2{{2.0, 10.0}, 0.0});
      // Crumbs of event 0 every metre along the stem and into the branch, d falling toward its end.
      const std::vector<Vec2> line{{2.0, 10.0}, {13.0, 10.0}, {13.0, north ? 19.5 : 1.5}};
      double d = 0.0;
      for (std::size_t i = line.size() - 1; i > 0; --i) {
        const int n = static_cast<int>(std::ceil((line[i - 1] - line[i]).norm()));
        for (int k = 0; k < n; ++k)
          drive.trail.add_crumb(core::Crumb{0, line[i] + (line[i - 1] - line[i]) * (double(k) / n), d += 4.0, 0.0, 0.0});
      }
      drive.run(80.0);
      if (north) {
        EXPECT_GT(drive.max_y, 17.0) << l.name << ": did not take the north branch";
        EXPECT_GT(drive.min_y, 8.0) << l.name;
      } else {
        EXPECT_LT(drive.min_y, 3.0) << l.name << ": did not take the south branch";
        EXPECT_LT(drive.max_y, 12.0) << l.name;
      }
      EXPECT_EQ(drive.world.contacts(drive.body), 0u) << l.name;
    }
  }
}
