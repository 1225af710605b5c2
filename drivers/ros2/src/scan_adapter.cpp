#include "lost/ros2/scan_adapter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace lost::ros2 {

std::optional<std::string> adapt_scan(const RawScan& in, drivers::LaserScan& out, ScanAdaptation* stats) {
  constexpr double kPi = std::numbers::pi;
  if (!std::isfinite(in.angle_min) || !std::isfinite(in.angle_increment) || in.angle_increment == 0.0 ||
      std::abs(in.angle_increment) > kPi)
    return "angle_increment must be finite, non-zero and at most pi";
  if (!std::isfinite(in.range_max) || !(in.range_max > 0.0)) return "range_max must be finite and positive";
  if (!std::isfinite(in.range_min) || in.range_min < 0.0 || in.range_min >= in.range_max)
    return "range_min must be finite, at least 0 and below range_max";
  if (in.ranges.empty() || in.ranges.size() > kMaxInputBeams) return "ranges must hold 1 to 100000 beams";
  if (std::abs(in.angle_increment) * static_cast<double>(in.ranges.size() - 1) > 2.0 * kPi + 1e-3)
    return "the beams span more than 360 degrees";

  const double step = kPi / (kBeams - 1);
  const double range_max = std::min(in.range_max, kRangeCap);
  out.angle_min = -0.5 * kPi;
  out.angle_increment = step;
  out.range_max = range_max;
  out.ranges.assign(kBeams, std::numeric_limits<float>::quiet_NaN());   // NaN: not yet covered
  // Each input beam covers half its increment either side, and at least the nearest output beam.
  const double half_span = 0.5 * std::abs(in.angle_increment);
  ScanAdaptation s;
  for (std::size_t i = 0; i < in.ranges.size(); ++i) {
    const float r = in.ranges[i];
    double value;
    if (std::isnan(r) || (std::isfinite(r) && r < in.range_min)) {
      ++s.ignored;
      continue;
    }
    if (r == -std::numeric_limits<float>::infinity())   // REP 117: too close to measure; never beyond the cap
      value = std::min(std::max(in.range_min, 0.01), range_max);
    else if (r == std::numeric_limits<float>::infinity() || r >= range_max)
      value = range_max;
    else
      value = r;
    const double a = core::wrap_angle(in.angle_min + static_cast<double>(i) * in.angle_increment);
    if (a < -0.5 * kPi - half_span - step || a > 0.5 * kPi + half_span + step) continue;   // behind the body
    const double centre = (a + 0.5 * kPi) / step;
    const double reach = half_span / step + 1e-6;   // spans meet: a beam on the seam goes to both
    const long first = std::max(0L, static_cast<long>(std::ceil(centre - reach)));
    const long last = std::min<long>(kBeams - 1, static_cast<long>(std::floor(centre + reach)));
    auto put = [&](long k) {
      float& o = out.ranges[static_cast<std::size_t>(k)];
      if (std::isnan(o) || value < o) o = static_cast<float>(value);
    };
    if (first > last) {
      const long nearest = std::lround(centre);
      if (nearest >= 0 && nearest < kBeams) put(nearest);
    } else {
      for (long k = first; k <= last; ++k) put(k);
    }
  }
  for (float& o : out.ranges)
    if (std::isnan(o)) {
      ++s.unseen;
      o = static_cast<float>(range_max);
    }
  if (stats) *stats = s;
  return std::nullopt;
}

}  // namespace lost::ros2
