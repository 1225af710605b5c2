#pragma once
// II-A.5: the similarity transform (translation, rotation, scale) that maps a
// sender's localization space onto the receiver's, from the Places both know.
#include <cmath>
#include <span>
#include <string>

#include "lost/core/expected.hpp"
#include "lost/core/geometry.hpp"
#include "lost/core/params.hpp"

namespace lost::core {

// x' = scale * R(rotation) * x + translation.
struct Similarity2 {
  double scale = 1.0;
  double rotation = 0.0;   // rad
  Vec2 translation{0.0, 0.0};

  static Similarity2 identity() { return {}; }
  static Similarity2 translate(const Vec2& t) { return {1.0, 0.0, t}; }

  Vec2 apply(const Vec2& p) const { return linear()(p); }
  // apply() with its cosine and sine taken once, for mapping many points:
  // the same arithmetic, so the same results to the bit.
  struct Linear {
    double c, s;
    Vec2 t;
    Vec2 operator()(const Vec2& p) const { return {c * p.x() - s * p.y() + t.x(), s * p.x() + c * p.y() + t.y()}; }
  };
  Linear linear() const { return {std::cos(rotation) * scale, std::sin(rotation) * scale, translation}; }
  Similarity2 inverse() const;
  Similarity2 then(const Similarity2& next) const;  // next(this(x))
};

// One Place known to both trails: where the sender has it, where the receiver has it.
struct PlacePair {
  Vec2 sender;
  Vec2 receiver;
};

enum class TransformError {
  no_pairs,           // nothing to fit
  degenerate_places,  // common Places closer than the minimum baseline
  implausible_scale,  // |ln scale| beyond the gate
};

// The least-squares similarity over the pairs (Umeyama 1991, closed form in 2D):
// one pair gives translation only, two give the exact map of one Place-to-Place
// vector onto the other, three or more give the best fit in the least-squares
// sense. Gated by `limits.min_baseline_m` and `limits.max_abs_log_scale`.
Expected<Similarity2, TransformError> similarity_from_places(std::span<const PlacePair> pairs,
                                                             const TrailLimits& limits);

std::string_view to_string(TransformError e);

}  // namespace lost::core
