// Trail query (II-D), nearest crumb (the explorer's) and merge (II-A.5) cost
// against trail size, the query indexed against a linear scan. Crumbs are
// spread at a constant density (2.5 per m^2, two Events: a busy corridor) over
// a square that grows with their number, so the figures show cost against
// trail size, not against crowding.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "lost/core/merge.hpp"
#include "lost/core/trail.hpp"

using namespace lost::core;

namespace {
double half_side(std::size_t crumbs) { return 0.5 * std::sqrt(static_cast<double>(crumbs) / 2.5); }

Trail make_trail(std::size_t crumbs) {
  Trail trail(1.5, 1e9, crumbs + 1);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> pos(-half_side(crumbs), half_side(crumbs)), d(0.0, 300.0);
  for (std::size_t i = 0; i < crumbs; ++i)
    trail.add_crumb(Crumb{static_cast<EventId>(i % 2), {pos(rng), pos(rng)}, d(rng), 0.0, static_cast<double>(i)});
  trail.experience(0, {0.0, 0.0}, 0.0);
  trail.experience(1, {30.0, 10.0}, 0.0);
  return trail;
}

template <bool Indexed>
void BM_Query(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Trail trail = make_trail(n);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> pos(-half_side(n), half_side(n));
  for (auto _ : state) {
    const Vec2 at{pos(rng), pos(rng)};
    auto hint = Indexed ? trail.best_crumb_near(0, at, 1.5) : trail.best_crumb_near_linear(0, at, 1.5);
    benchmark::DoNotOptimize(hint);
  }
  state.SetItemsProcessed(state.iterations());
}

// The explorer's question: where does the trail to an Event come nearest?
// Rings of cells outward; when the Event has few cells (Sparse: 16 crumbs of
// it among N of the other, a trail to a goal only just found), one pass over
// every cell instead.
template <bool Sparse>
void BM_Nearest(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Trail trail = Sparse ? Trail(1.5, 1e9, n + 1) : make_trail(n);
  std::mt19937 rng(3);
  if (Sparse) {
    std::uniform_real_distribution<double> spread(-half_side(n), half_side(n));
    for (std::size_t i = 0; i < n; ++i)
      trail.add_crumb(Crumb{static_cast<EventId>(i < 16 ? 0 : 1), {spread(rng), spread(rng)}, 1.0, 0.0, 0.0});
  }
  std::uniform_real_distribution<double> pos(-half_side(n), half_side(n));
  for (auto _ : state) {
    auto where = trail.nearest_crumb(0, Vec2{pos(rng), pos(rng)});
    benchmark::DoNotOptimize(where);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Merge(benchmark::State& state) {
  Trail trail = make_trail(static_cast<std::size_t>(state.range(0)));
  EventSet events({"home", "source"});
  TrailPacket packet{"bug", 0, 0.0, {{"home", {0.2, -0.1}}, {"source", {29.0, 12.0}}}, {{"home", {5.0, 1.0}, 20.0, 0.0}}};
  const CheckedTrail checked = check_packet(packet, events, TrailLimits{}).value();
  double now = 1.0;
  for (auto _ : state) {
    auto r = merge_trail(trail, checked, MergePolicy::optimistic, TrailLimits{}, now);
    benchmark::DoNotOptimize(r);
    trail.decay(now);   // steady state: as many leave as arrive
    now += 1.0;
  }
  state.SetItemsProcessed(state.iterations());
}
}  // namespace

BENCHMARK(BM_Query<true>)->Name("query/indexed")->RangeMultiplier(10)->Range(1'000, 1'000'000);
BENCHMARK(BM_Query<false>)->Name("query/linear")->RangeMultiplier(10)->Range(1'000, 1'000'000);
BENCHMARK(BM_Nearest<false>)->Name("nearest/rings")->RangeMultiplier(10)->Range(1'000, 1'000'000);
BENCHMARK(BM_Nearest<true>)->Name("nearest/sparse_goal")->RangeMultiplier(10)->Range(1'000, 1'000'000);
BENCHMARK(BM_Merge)->Name("merge/indexed")->RangeMultiplier(10)->Range(1'000, 1'000'000);

BENCHMARK_MAIN();
