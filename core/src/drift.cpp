#include "lost/core/drift.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "lost/core/units.hpp"

namespace lost::core {

namespace {
constexpr double kClosureBlurM = 2.0;   // m: how far apart two triggers of one Event's 1 m radius can be
}  // namespace

std::optional<double> fit_loop_drift(const PathHistory& path, double t0, std::span<const Visit> visits, const LoopFit& fit) {
  // The Event's trigger radius blurs each closure by a metre or so, which
  // matters less the longer the loops: the estimate sharpens as the history grows.
  std::vector<double> times;
  std::vector<std::pair<std::size_t, std::size_t>> loops;
  for (std::size_t i = 0; i < visits.size(); ++i) {
    times.push_back(visits[i].t);
    for (std::size_t j = 0; j < i; ++j)
      if (visits[j].event == visits[i].event) {
        loops.emplace_back(j, i);
        break;
      }
  }
  double span = 0.0;
  for (const auto& [a, b] : loops) span = std::max(span, times[b] - times[a]);
  if (loops.empty() || span < fit.min_span_s) return std::nullopt;
  const auto misclosure = [&](double rate) {
    const std::vector<Vec2> at = path.resummed_at(rate, t0, times);
    double sum = 0.0;
    for (const auto& [a, b] : loops) sum += (at[b] - at[a]).squaredNorm();
    return sum;
  };
  // A coarse scan (5 degrees over the longest loop per step) finds the right
  // basin, within a quarter turn of the last estimate once there is one; a
  // golden-section search then refines it.
  const double max_rate = fit.max_rate;
  const double step = deg_to_rad(5.0) / span;
  const double blur = static_cast<double>(loops.size()) * kClosureBlurM * kClosureBlurM;
  // A long winding loop can close at more than one rate. Of the rates that
  // close every loop within the Event's blur, take the one nearest the last
  // estimate (or, before any, nearest the team's estimate or none at all).
  const auto scan = [&](double center, double half) {
    std::vector<double> rates, costs;
    for (double r = std::max(-max_rate, center - half); r <= std::min(max_rate, center + half); r += step) {
      rates.push_back(r);
      costs.push_back(misclosure(r));
    }
    std::optional<double> nearest, lowest;
    double lowest_cost = 0.0;
    for (std::size_t i = 0; i < rates.size(); ++i) {
      if (!lowest || costs[i] < lowest_cost) {
        lowest = rates[i];
        lowest_cost = costs[i];
      }
      const bool local_min = (i == 0 || costs[i] <= costs[i - 1]) && (i + 1 == rates.size() || costs[i] <= costs[i + 1]);
      if (local_min && costs[i] <= blur && (!nearest || std::abs(rates[i] - fit.last_rate) < std::abs(*nearest - fit.last_rate)))
        nearest = rates[i];
    }
    return std::pair{nearest, lowest};
  };
  // A first estimate from team-mates (fit_team_drift) does not narrow the
  // scan: theirs may be as far off as this robot's own frame. And when no rate
  // near the last estimate closes the loops, that estimate was a wrong basin
  // (a first loop of 99 minutes at 10 deg/min settled on 6.5): look everywhere.
  // If nothing anywhere closes them, the lowest misclosure near the estimate stands.
  auto [nearest, lowest] = fit.last_from_loops ? scan(fit.last_rate, std::clamp(deg_to_rad(90.0) / span, 4.0 * step, max_rate))
                                         : scan(0.0, max_rate);
  if (!nearest && fit.last_from_loops) nearest = scan(0.0, max_rate).first;
  if (!lowest) return std::nullopt;
  const double best = nearest.value_or(*lowest);
  constexpr double kGolden = 0.6180339887498949;
  double lo = best - step, hi = best + step;
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double f1 = misclosure(x1), f2 = misclosure(x2);
  for (int i = 0; i < 30; ++i) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kGolden * (hi - lo);
      f1 = misclosure(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kGolden * (hi - lo);
      f2 = misclosure(x2);
    }
  }
  const double rate = 0.5 * (lo + hi);
  if (std::abs(rate) > max_rate) return std::nullopt;   // implausible: keep the last estimate
  return rate;
}

std::optional<double> fit_team_drift(const PathHistory& path, double t0, double from, double to, double bearing,
                                     double max_rate) {
  const std::vector<double> ends{from, to};
  const auto misalignment = [&](double rate) {
    const std::vector<Vec2> at = path.resummed_at(rate, t0, ends);
    const Vec2 way = at[1] - at[0];
    return wrap_angle(std::atan2(way.y(), way.x()) - bearing);
  };
  // Secant steps: the misalignment is close to linear in the rate.
  double r0 = 0.0, f0 = misalignment(r0);
  double r1 = deg_to_rad(1.0) / 60.0, f1 = misalignment(r1);
  for (int i = 0; i < 8 && std::abs(f1) > deg_to_rad(0.2) && f1 != f0; ++i) {
    const double r2 = std::clamp(r1 - f1 * (r1 - r0) / (f1 - f0), -max_rate, max_rate);
    r0 = r1;
    f0 = f1;
    r1 = r2;
    f1 = misalignment(r1);
  }
  if (std::abs(f1) > deg_to_rad(2.0)) return std::nullopt;   // no rate within reason explains the difference
  return r1;
}

}  // namespace lost::core
