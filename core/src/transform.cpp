#include "lost/core/transform.hpp"

#include <cmath>
#include <complex>
#include <string>

namespace lost::core {

Similarity2 Similarity2::inverse() const {
  Similarity2 inv{1.0 / scale, -rotation, {0.0, 0.0}};
  inv.translation = -inv.apply(translation);
  return inv;
}

Similarity2 Similarity2::then(const Similarity2& next) const {
  Similarity2 out{scale * next.scale, wrap_angle(rotation + next.rotation), {0.0, 0.0}};
  out.translation = next.apply(translation);
  return out;
}

Expected<Similarity2, TransformError> similarity_from_places(std::span<const PlacePair> pairs,
                                                             const TrailLimits& limits) {
  using C = std::complex<double>;
  if (pairs.empty()) return Error<TransformError>{TransformError::no_pairs, "no common Places"};
  if (pairs.size() == 1) return Similarity2::translate(pairs[0].receiver - pairs[0].sender);

  C mean_a{0.0, 0.0}, mean_b{0.0, 0.0};
  for (const auto& p : pairs) {
    mean_a += C{p.sender.x(), p.sender.y()};
    mean_b += C{p.receiver.x(), p.receiver.y()};
  }
  mean_a /= static_cast<double>(pairs.size());
  mean_b /= static_cast<double>(pairs.size());

  // With points as complex numbers, the similarity is b = z a + t, and the
  // least-squares z is sum(conj(a') b') / sum(|a'|^2) over centred points.
  C cross{0.0, 0.0};
  double spread_a = 0.0, spread_b = 0.0;
  for (const auto& p : pairs) {
    const C a = C{p.sender.x(), p.sender.y()} - mean_a;
    const C b = C{p.receiver.x(), p.receiver.y()} - mean_b;
    cross += std::conj(a) * b;
    spread_a += std::norm(a);
    spread_b += std::norm(b);
  }
  // sqrt(2 * spread) equals the baseline |A - B| for two Places; the same
  // measure generalises to many.
  const double baseline_a = std::sqrt(2.0 * spread_a / static_cast<double>(pairs.size() - 1));
  const double baseline_b = std::sqrt(2.0 * spread_b / static_cast<double>(pairs.size() - 1));
  if (!(baseline_a >= limits.min_baseline_m) || !(baseline_b >= limits.min_baseline_m)) {
    return Error<TransformError>{TransformError::degenerate_places,
                                 "common Places " + std::to_string(std::min(baseline_a, baseline_b)) +
                                     " m apart, below the " + std::to_string(limits.min_baseline_m) +
                                     " m baseline"};
  }
  const C z = cross / spread_a;
  const double scale = std::abs(z);
  if (!(std::abs(std::log(scale)) <= limits.max_abs_log_scale)) {
    return Error<TransformError>{TransformError::implausible_scale,
                                 "scale " + std::to_string(scale) + " is implausible for odometric frames"};
  }
  const C t = mean_b - z * mean_a;
  return Similarity2{scale, std::arg(z), Vec2{t.real(), t.imag()}};
}

std::string_view to_string(TransformError e) {
  switch (e) {
    case TransformError::no_pairs: return "no_pairs";
    case TransformError::degenerate_places: return "degenerate_places";
    case TransformError::implausible_scale: return "implausible_scale";
  }
  return "unknown";
}

}  // namespace lost::core
