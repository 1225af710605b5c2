#include "lost/sim/world.hpp"

#include <algorithm>
#include <cmath>

namespace lost::sim {

using core::Vec2;

World::World(OccupancyMap map, std::vector<Place> places, BodyParams body, LaserParams laser, std::uint64_t seed)
    : map_(std::move(map)), field_(map_), places_(std::move(places)), body_(body), laser_(laser), seed_(seed),
      walls_(map_) {
  cos_.resize(laser_.beams);
  sin_.resize(laser_.beams);
  for (int i = 0; i < laser_.beams; ++i) {
    const double a = laser_angle_min() + i * laser_increment();
    cos_[i] = std::cos(a);
    sin_[i] = std::sin(a);
  }
  grid_w_ = std::max(1, static_cast<int>(std::ceil(map_.size_x() / grid_cell_)));
  grid_h_ = std::max(1, static_cast<int>(std::ceil(map_.size_y() / grid_cell_)));
  grid_.resize(static_cast<std::size_t>(grid_w_) * grid_h_);
}

std::optional<BodyId> World::add_body(const core::Pose2& pose, const OdometryError& error) {
  if (!core::is_finite(pose.position) || !free_of_walls(pose.position)) return std::nullopt;
  for (const Body& b : bodies_)
    if (b.active && (b.pose.position - pose.position).norm() < 2.0 * body_.radius) return std::nullopt;
  Body b;
  b.pose = pose;
  b.error = error;
  b.rng.seed(seed_ * 0x9E3779B97F4A7C15ULL + bodies_.size() + 1);
  bodies_.push_back(std::move(b));
  rebuild_body_grid();
  return bodies_.size() - 1;
}

void World::command(BodyId id, double v, double omega) {
  Body& b = bodies_.at(id);
  b.v_cmd = std::isfinite(v) ? std::clamp(v, -body_.max_speed, body_.max_speed) : 0.0;
  b.omega_cmd = std::isfinite(omega) ? std::clamp(omega, -body_.max_turn_rate, body_.max_turn_rate) : 0.0;
}

void World::set_goal(BodyId id, const std::string& event) {
  Body& b = bodies_.at(id);
  if (b.goal != event) b.raised.clear();
  b.goal = event;
}

void World::set_active(BodyId id, bool active) {
  bodies_.at(id).active = active;
  bodies_.at(id).v = bodies_.at(id).omega = 0.0;
  rebuild_body_grid();
}

void World::rebuild_body_grid() {
  for (auto& cell : grid_) cell.clear();
  for (BodyId i = 0; i < bodies_.size(); ++i) {
    if (!bodies_[i].active) continue;
    const Vec2 rel = bodies_[i].pose.position - map_.origin();
    const int cx = std::clamp(static_cast<int>(rel.x() / grid_cell_), 0, grid_w_ - 1);
    const int cy = std::clamp(static_cast<int>(rel.y() / grid_cell_), 0, grid_h_ - 1);
    grid_[static_cast<std::size_t>(cy) * grid_w_ + cx].push_back(Placed{i, bodies_[i].pose.position});
  }
}

template <class F>
void World::for_bodies_near(const Vec2& p, double reach, F&& f) const {
  const Vec2 rel = p - map_.origin();
  const int x0 = std::clamp(static_cast<int>(std::floor((rel.x() - reach) / grid_cell_)), 0, grid_w_ - 1);
  const int x1 = std::clamp(static_cast<int>(std::floor((rel.x() + reach) / grid_cell_)), 0, grid_w_ - 1);
  const int y0 = std::clamp(static_cast<int>(std::floor((rel.y() - reach) / grid_cell_)), 0, grid_h_ - 1);
  const int y1 = std::clamp(static_cast<int>(std::floor((rel.y() + reach) / grid_cell_)), 0, grid_h_ - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      for (const Placed& other : grid_[static_cast<std::size_t>(y) * grid_w_ + x]) f(other);
}

bool World::blocked_by_body(BodyId id, const Vec2& p) const {
  bool blocked = false;
  const double min_gap2 = 4.0 * body_.radius * body_.radius;
  const Vec2& here = bodies_[id].pose.position;
  for_bodies_near(p, 2.0 * body_.radius, [&](const Placed& other) {
    if (other.id == id || blocked) return;
    const Vec2& q = bodies_[other.id].pose.position;   // moved already, perhaps, in this step
    // Moving apart is always allowed, so two touching bodies never lock.
    if ((q - p).squaredNorm() < min_gap2 && (q - p).squaredNorm() < (q - here).squaredNorm()) blocked = true;
  });
  return blocked;
}

void World::move(BodyId id, double dt) {
  Body& b = bodies_[id];
  // Acceleration limits.
  const double dv = std::clamp(b.v_cmd - b.v, -body_.max_accel * dt, body_.max_accel * dt);
  const double dw = std::clamp(b.omega_cmd - b.omega, -body_.max_turn_accel * dt, body_.max_turn_accel * dt);
  b.v += dv;
  b.omega += dw;

  // Advance along the arc in sub-steps no longer than a fraction of the radius:
  // with every sub-step checked, no body tunnels through a wall or a body.
  const double ds_total = b.v * dt, dth_total = b.omega * dt;
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(ds_total) / (0.2 * body_.radius))));
  double moved = 0.0, turned = 0.0;
  bool contact = false;
  for (int i = 0; i < n; ++i) {
    const double ds = ds_total / n, dth = dth_total / n;
    const double mid = b.pose.theta + 0.5 * dth;
    const Vec2 next = b.pose.position + ds * Vec2{std::cos(mid), std::sin(mid)};
    b.pose.theta = core::wrap_angle(b.pose.theta + dth);   // a disc always turns freely
    turned += dth;
    if (ds != 0.0 && (!free_of_walls(next) || blocked_by_body(id, next))) {
      contact = true;
      continue;
    }
    b.pose.position = next;
    moved += ds;
  }
  if (contact) {
    ++b.contacts;
    b.v = 0.0;
  }
  b.travelled += std::abs(moved);

  // What the encoders report: the true motion, scaled, with noise, plus the
  // systematic heading drift, as wheel increments.
  std::normal_distribution<double> unit(0.0, 1.0);
  const double scale = 1.0 + b.error.wheel_scale;
  const double noisy_ds = moved * scale + b.error.noise * std::abs(moved) * unit(b.rng);
  const double drift = core::deg_to_rad(b.error.drift_deg_per_min) / 60.0 * dt;
  const double noisy_dth = turned + drift + b.error.noise * std::abs(moved) * unit(b.rng);
  const auto inc = core::wheel_increment_for(noisy_ds, noisy_dth, body_.wheel_base);
  b.odo.left += inc.left;
  b.odo.right += inc.right;
}

void World::step(double dt) {
  if (!(dt > 0.0)) return;
  for (BodyId i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].active) move(i, dt);
  rebuild_body_grid();
  time_ += dt;
  // Events: the experimenter gives or takes resource within the Place's radius,
  // when that Event is what the robot is looking for.
  for (Body& b : bodies_) {
    if (!b.active || b.goal.empty() || b.raised == b.goal) continue;
    for (const Place& p : places_) {
      if (p.event != b.goal) continue;
      if ((b.pose.position - p.position).norm() <= p.radius) {
        b.events.push_back(p.event);
        b.raised = p.event;
        break;
      }
    }
  }
}

core::WheelIncrement World::take_odometry(BodyId id) {
  const auto inc = bodies_.at(id).odo;
  bodies_[id].odo = {};
  return inc;
}

std::vector<std::string> World::take_events(BodyId id) {
  std::vector<std::string> out;
  out.swap(bodies_.at(id).events);
  return out;
}

double World::trace(const Vec2& origin, const Vec2& dir, double max_range) const {
  // Sphere tracing: advance by the clearance the distance field vouches for;
  // near a wall, creep in half-cells and test the cell itself.
  const double res = map_.resolution();
  double t = 0.0;
  while (t < max_range) {
    const Vec2 p = origin + t * dir;
    const double safe = field_.clearance(p);
    if (safe > 0.5 * res) {
      t += safe;
      continue;
    }
    if (map_.occupied_at(p)) return t;
    t += 0.5 * res;
  }
  return max_range;
}

double World::cast_ray(const Vec2& origin, double angle, double max_range) const {
  return trace(origin, Vec2{std::cos(angle), std::sin(angle)}, max_range);
}

void World::scan(BodyId id, std::vector<float>& ranges) {
  Body& b = bodies_.at(id);
  ranges.resize(laser_.beams);
  const double inc = laser_increment();
  const double c = std::cos(b.pose.theta), s = std::sin(b.pose.theta);
  const Vec2 origin = b.pose.position;
  thread_local std::vector<Vec2> dirs;   // scans of different bodies may run on different threads at once
  dirs.resize(laser_.beams);
  for (int i = 0; i < laser_.beams; ++i) dirs[i] = Vec2{c * cos_[i] - s * sin_[i], s * cos_[i] + c * sin_[i]};
  std::fill(ranges.begin(), ranges.end(), static_cast<float>(laser_.range_max));
  walls_.cast(origin, b.pose.theta, laser_.range_max, laser_angle_min(), inc, laser_.beams, dirs.data(), ranges.data());
  // Other bodies: each shadows the beams its disc subtends.
  for_bodies_near(origin, laser_.range_max + body_.radius, [&](const Placed& other) {
    if (other.id == id) return;
    const Vec2 rel = other.position - origin;
    const double dist = rel.norm();
    if (dist <= body_.radius || dist > laser_.range_max + body_.radius) return;
    const double bearing = core::wrap_angle(std::atan2(rel.y(), rel.x()) - b.pose.theta);
    const double half = std::asin(std::min(1.0, body_.radius / dist));
    const int lo = std::max(0, static_cast<int>(std::ceil((bearing - half - laser_angle_min()) / inc)));
    const int hi = std::min(laser_.beams - 1, static_cast<int>(std::floor((bearing + half - laser_angle_min()) / inc)));
    for (int i = lo; i <= hi; ++i) {
      const double along = dirs[i].dot(rel), lateral = dirs[i].x() * rel.y() - dirs[i].y() * rel.x();
      const double h2 = body_.radius * body_.radius - lateral * lateral;
      if (h2 < 0.0) continue;
      const double t = along - std::sqrt(h2);
      if (t > 0.0 && t < ranges[i]) ranges[i] = static_cast<float>(t);
    }
  });
  if (laser_.range_noise > 0.0) {
    // Range noise is drawn 361 times a scan: a table of normal samples indexed
    // by a xorshift stream is as good for a sensor and far cheaper than
    // std::normal_distribution.
    static const std::vector<float> normal_table = [] {
      std::mt19937_64 gen(20260101);
      std::normal_distribution<float> n(0.0f, 1.0f);
      std::vector<float> t(1 << 16);
      for (auto& v : t) v = n(gen);
      return t;
    }();
    std::uint64_t x = b.rng() | 1;
    const auto sigma = static_cast<float>(laser_.range_noise);
    const auto top = static_cast<float>(laser_.range_max - 1e-3);
    for (auto& r : ranges) {
      if (r >= laser_.range_max) continue;
      x ^= x >> 12; x ^= x << 25; x ^= x >> 27;
      const float noise = sigma * normal_table[(x * 0x2545F4914F6CDD1DULL) >> 48];
      r = std::clamp(r + noise, 0.0f, top);
    }
  }
}

}  // namespace lost::sim
