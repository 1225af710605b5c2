#pragma once
// The 2-D world simulator: a map, Pioneer-2DX-like disc bodies with speed and
// acceleration limits, a SICK-LMS-like laser, odometry with seeded errors, and
// the ground-truth Places that raise Events. A body never knows which
// controller drives it.
//
// Use: add bodies, then each control period set every body's command and goal,
// call step(dt), and read each body's scan, odometry increment and Events.
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "lost/core/odometry.hpp"
#include "lost/sim/distance_field.hpp"
#include "lost/sim/map.hpp"
#include "lost/sim/wall_edges.hpp"

namespace lost::sim {

struct BodyParams {
  double radius = 0.25;             // m: Pioneer 2DX as a disc
  double wheel_base = 0.33;         // m
  double max_speed = 0.75;          // m/s
  double max_turn_rate = 1.75;      // rad/s (about 100 degrees/s)
  double max_accel = 0.5;           // m/s^2
  double max_turn_accel = 3.0;      // rad/s^2
};

struct LaserParams {
  double fov = 3.14159265358979323846;   // 180 degrees
  int beams = 361;                        // two per degree, both ends included
  double range_max = 8.0;                 // m
  double range_noise = 0.01;              // m, standard deviation
};

// Odometry errors of one body. Heading drift is systematic and signed.
struct OdometryError {
  double drift_deg_per_min = 0.0;   // added to the odometric heading at this rate, moving or not
  double wheel_scale = 0.0;         // both wheels read (1 + wheel_scale) x true distance
  double noise = 0.005;             // random error per metre travelled (fraction, std dev)
};

struct Place {
  std::string event;
  core::Vec2 position{0.0, 0.0};
  double radius = 1.0;
};

using BodyId = std::size_t;

class World {
 public:
  World(OccupancyMap map, std::vector<Place> places, BodyParams body = {}, LaserParams laser = {},
        std::uint64_t seed = 1);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // A body at `pose` (map frame). Returns its id; fails (nullopt) if the pose is
  // inside a wall or another body.
  std::optional<BodyId> add_body(const core::Pose2& pose, const OdometryError& error);

  // What the body is asked to do over the next step(s).
  void command(BodyId id, double v, double omega);
  // The Event the body wants next; it receives it within that Place's radius.
  void set_goal(BodyId id, const std::string& event);
  // Takes a body out of the world (a robot switched off) or puts it back.
  void set_active(BodyId id, bool active);

  void step(double dt);
  double time() const { return time_; }

  // Sensing, for the period since the previous take_*.
  core::WheelIncrement take_odometry(BodyId id);
  std::vector<std::string> take_events(BodyId id);
  // Casts the laser of `id` now into `ranges` (resized to the beam count).
  // Scans of different bodies may run at once, on different threads, between
  // two step() calls: a scan changes only its own body's noise stream.
  void scan(BodyId id, std::vector<float>& ranges);

  // Ground truth, for logs, tests and figures only: never given to a controller.
  const core::Pose2& true_pose(BodyId id) const { return bodies_[id].pose; }
  double true_speed(BodyId id) const { return bodies_[id].v; }
  std::uint64_t contacts(BodyId id) const { return bodies_[id].contacts; }
  double distance_travelled(BodyId id) const { return bodies_[id].travelled; }
  std::size_t body_count() const { return bodies_.size(); }

  const OccupancyMap& map() const { return map_; }
  const DistanceField& field() const { return field_; }
  const std::vector<Place>& places() const { return places_; }
  const BodyParams& body_params() const { return body_; }
  const LaserParams& laser_params() const { return laser_; }
  double laser_angle_min() const { return -0.5 * laser_.fov; }
  double laser_increment() const { return laser_.fov / (laser_.beams - 1); }

  // Distance along a ray from `origin` to the first wall, up to `max_range`
  // (no bodies), by sphere tracing on the distance field: the reference that
  // the scan's wall-edge casting is tested and benchmarked against.
  double cast_ray(const core::Vec2& origin, double angle, double max_range) const;
  // True when a disc of the body radius at p touches no wall.
  bool free_of_walls(const core::Vec2& p) const { return field_.clearance(p) >= body_.radius; }

 private:
  struct Body {
    core::Pose2 pose;
    double v = 0.0, omega = 0.0;            // actual
    double v_cmd = 0.0, omega_cmd = 0.0;    // commanded
    OdometryError error;
    core::WheelIncrement odo{};             // reported since the last take
    std::vector<std::string> events;        // raised since the last take
    std::string goal, raised;
    std::uint64_t contacts = 0;
    double travelled = 0.0;
    bool active = true;
    std::mt19937_64 rng;
  };
  double trace(const core::Vec2& origin, const core::Vec2& dir, double max_range) const;
  void move(BodyId id, double dt);
  bool blocked_by_body(BodyId id, const core::Vec2& p) const;
  void rebuild_body_grid();
  template <class F>
  void for_bodies_near(const core::Vec2& p, double reach, F&& f) const;

  OccupancyMap map_;
  DistanceField field_;
  std::vector<Place> places_;
  BodyParams body_;
  LaserParams laser_;
  std::uint64_t seed_;
  double time_ = 0.0;
  std::vector<Body> bodies_;
  std::vector<double> cos_, sin_;

  WallEdges walls_;

  // Uniform grid of bodies, rebuilt every step: cell -> the bodies in it,
  // each with its position at the rebuild, which is where it still is while
  // scans run (between steps); a scan reads those instead of each Body's
  // cache lines. A body moving within a step reads the others' live poses.
  struct Placed {
    BodyId id;
    core::Vec2 position;
  };
  double grid_cell_ = 2.0;
  int grid_w_ = 0, grid_h_ = 0;
  std::vector<std::vector<Placed>> grid_;
};

}  // namespace lost::sim
