// The simulator's hot paths on the office map: a full 361-beam scan (wall
// edges, as World::scan casts it, against sphere tracing on the distance
// field), a body's collision check, one 10 Hz step of a whole team, and the
// controller's step on the scans it would read.
#include <benchmark/benchmark.h>

#include <random>

#include "lost/core/controller.hpp"
#include "lost/sim/scenario.hpp"
#include "lost/sim/world.hpp"

using namespace lost;

namespace {
const sim::Scenario& office() {
  static const sim::Scenario s = sim::load_scenario(LOST_DEPLOY_DIR "/scenarios/office.yaml").value();
  return s;
}
std::vector<core::Pose2> free_poses(const sim::World& world, std::size_t n) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(0.0, world.map().size_x()), y(0.0, world.map().size_y()), th(-3.14, 3.14);
  std::vector<core::Pose2> out;
  while (out.size() < n) {
    const core::Pose2 p{{x(rng), y(rng)}, th(rng)};
    if (world.free_of_walls(p.position)) out.push_back(p);
  }
  return out;
}
}  // namespace

static void BM_ScanEdges(benchmark::State& state) {
  sim::World world(office().map, {});
  const auto poses = free_poses(world, 256);
  std::vector<sim::BodyId> ids;
  for (const auto& p : poses) ids.push_back(world.add_body(p, {}).value_or(0));
  std::vector<float> ranges;
  std::size_t i = 0;
  for (auto _ : state) {
    world.scan(ids[i++ % ids.size()], ranges);
    benchmark::DoNotOptimize(ranges.data());
  }
  state.SetItemsProcessed(state.iterations() * 361);
}
BENCHMARK(BM_ScanEdges)->Name("scan/wall_edges");

static void BM_ScanSphereTrace(benchmark::State& state) {
  sim::World world(office().map, {});
  const auto poses = free_poses(world, 256);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& p = poses[i++ % poses.size()];
    for (int b = 0; b < 361; ++b)
      benchmark::DoNotOptimize(world.cast_ray(p.position, p.theta + world.laser_angle_min() + b * world.laser_increment(), 8.0));
  }
  state.SetItemsProcessed(state.iterations() * 361);
}
BENCHMARK(BM_ScanSphereTrace)->Name("scan/sphere_trace");

static void BM_CollisionCheck(benchmark::State& state) {
  sim::World world(office().map, {});
  const auto poses = free_poses(world, 1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(world.free_of_walls(poses[i++ % poses.size()].position));
}
BENCHMARK(BM_CollisionCheck)->Name("collision/wall_check");

static void BM_WorldStep(benchmark::State& state) {
  // Every body moves and is scanned, as lost-sim does each control period.
  sim::World world(office().map, {});
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<sim::BodyId> ids;
  for (const auto& p : free_poses(world, n * 4)) {
    if (auto id = world.add_body(p, {})) ids.push_back(*id);
    if (ids.size() == n) break;
  }
  for (auto id : ids) world.command(id, 0.25, 0.1);
  std::vector<float> ranges;
  for (auto _ : state) {
    world.step(0.1);
    for (auto id : ids) world.scan(id, ranges);
  }
  state.counters["bodies"] = static_cast<double>(ids.size());
  state.SetItemsProcessed(state.iterations() * static_cast<long>(ids.size()));
}
BENCHMARK(BM_WorldStep)->Name("world/step_and_scan")->Arg(4)->Arg(16)->Arg(64);

static void BM_ControllerStep(benchmark::State& state) {
  // The controller's whole step on office scans, 64 robots about: its scan
  // analysis is the largest part of a lost-sim profile.
  sim::World world(office().map, {});
  std::vector<sim::BodyId> ids;
  for (const auto& p : free_poses(world, 256))
    if (auto id = world.add_body(p, {})) ids.push_back(*id);
  std::vector<std::vector<float>> scans(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) world.scan(ids[i], scans[i]);
  core::Controller controller(core::ControllerParams{}, 1);
  core::ControlInput in;
  in.scan.angle_min = world.laser_angle_min();
  in.scan.angle_increment = world.laser_increment();
  in.scan.range_max = 8.0;
  in.hint_heading = 0.3;
  in.hint_distance = 1.2;
  std::size_t i = 0;
  for (auto _ : state) {
    in.now += 0.1;
    in.scan.ranges = scans[i++ % scans.size()];
    benchmark::DoNotOptimize(controller.step(in));
  }
  state.counters["bodies"] = static_cast<double>(ids.size());
}
BENCHMARK(BM_ControllerStep)->Name("controller/step");

BENCHMARK_MAIN();
