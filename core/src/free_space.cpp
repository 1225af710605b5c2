#include "lost/core/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define LOST_FAN_AVX 1
#endif

namespace lost::core {

namespace {
constexpr std::size_t kPad = 4;   // the widest lane count

// What a point's test needs of the fan and the corridor.
struct Corridor {
  double w2;                   // half-width squared
  double w_steps;              // half-width over the fan's step
  double quarter_turn_steps;   // a right angle in steps
  double skip2;                // beyond this squared range a point is skipped
  long last;                   // the last direction
};

// The directions [k0, k1] whose corridors point (x, y), `steps` from the
// first direction, may enter; false when it is too far to matter.
inline __attribute__((always_inline)) bool span_of(double x, double y, double steps, const Corridor& c, long& k0,
                                                   long& k1) {
  const double r2 = x * x + y * y;
  if (r2 >= c.skip2) return false;
  const double reach =
      r2 <= c.w2 ? c.quarter_turn_steps : std::min(c.quarter_turn_steps, c.w_steps / std::sqrt(r2 - c.w2));
  // ceil and floor by truncation (no libm call): exact for spans that start
  // at or above 0; one below 0 starts at direction 0, which the corridor
  // test then judges exactly.
  const double from = steps - reach;
  const double to = steps + reach;
  k0 = from <= 0.0 ? 0L : static_cast<long>(from) + (static_cast<double>(static_cast<long>(from)) < from);
  k1 = std::min(c.last, static_cast<long>(to));
  return true;
}

#if defined(LOST_FAN_AVX)
// Four directions at a time, compiled for AVX whatever the build's target
// and called only where the CPU has it: the same operations as two lanes
// and one, so the same distances to the bit. The loop over points is in
// here too, so that each point costs no call.
__attribute__((target("avx"))) void judge_four(const FanPoints& points, const Corridor& corridor, const double* uc,
                                               const double* us, double* free_at) {
  const __m256d pw2 = _mm256_set1_pd(corridor.w2), zero = _mm256_setzero_pd();
  for (std::size_t j = 0; j < points.size; ++j) {
    const double x = points.x[j], y = points.y[j];
    long k0 = 0, k1 = -1;
    if (!span_of(x, y, points.steps[j], corridor, k0, k1)) continue;
    const __m256d px = _mm256_set1_pd(x), py = _mm256_set1_pd(y);
    for (long k = k0; k <= k1; k += 4) {   // one past k1 up to three: as with two lanes
      const __m256d c = _mm256_loadu_pd(uc + k), s = _mm256_loadu_pd(us + k), f = _mm256_loadu_pd(free_at + k);
      const __m256d along = _mm256_add_pd(_mm256_mul_pd(px, c), _mm256_mul_pd(py, s));
      const __m256d lat = _mm256_sub_pd(_mm256_mul_pd(px, s), _mm256_mul_pd(py, c));
      const __m256d lat2 = _mm256_mul_pd(lat, lat);
      const __m256d half_chord = _mm256_sqrt_pd(_mm256_max_pd(_mm256_sub_pd(pw2, lat2), zero));
      const __m256d gap = _mm256_max_pd(_mm256_sub_pd(along, half_chord), zero);
      const __m256d inside = _mm256_and_pd(_mm256_cmp_pd(along, zero, _CMP_GT_OQ), _mm256_cmp_pd(lat2, pw2, _CMP_LT_OQ));
      const __m256d this_point = _mm256_or_pd(_mm256_and_pd(inside, gap), _mm256_andnot_pd(inside, f));
      _mm256_storeu_pd(free_at + k, _mm256_min_pd(this_point, f));
    }
  }
}
#endif

bool cpu_has_avx() {
#if defined(LOST_FAN_AVX)
  return __builtin_cpu_supports("avx");
#else
  return false;
#endif
}
}  // namespace

CorridorFan::CorridorFan(std::span<const double> bearings, double step)
    : first_(bearings.empty() ? 0.0 : bearings.front()), step_(step), count_(bearings.size()),
      cos_(bearings.size() + kPad, 0.0), sin_(bearings.size() + kPad, 0.0), free_(bearings.size() + kPad),
      avx_(cpu_has_avx()) {
  for (std::size_t k = 0; k < count_; ++k) {
    cos_[k] = std::cos(bearings[k]);
    sin_[k] = std::sin(bearings[k]);
  }
}

void CorridorFan::free_distances(const FanPoints& points, double w, double exact_within, double cap,
                                 std::span<double> free, Lanes lanes) {
  const Corridor corridor{w * w, w / step_, std::numbers::pi / 2 / step_, (exact_within + w) * (exact_within + w),
                          static_cast<long>(count_) - 1};
  const double w2 = corridor.w2;
  std::fill(free_.begin(), free_.end(), cap);
  // Locals and raw pointers: a store to free_ could otherwise alias the
  // point and direction arrays, and force them to be read again each time.
  double* const free_at = free_.data();
  const double* const uc = cos_.data();
  const double* const us = sin_.data();
#if defined(LOST_FAN_AVX)
  if (lanes == Lanes::four && avx_) {
    judge_four(points, corridor, uc, us, free_at);
    std::copy_n(free_.begin(), std::min(free.size(), count_), free.begin());
    return;
  }
#endif
  for (std::size_t j = 0; j < points.size; ++j) {
    const double x = points.x[j], y = points.y[j];
    long k0 = 0, k1 = -1;
    if (!span_of(x, y, points.steps[j], corridor, k0, k1)) continue;
#if defined(__SSE2__)
    if (lanes != Lanes::one) {
      // Two directions at a time; one past k1 is judged as exactly (the point
      // misses its corridor, or it is padding with no direction at all).
      const __m128d px = _mm_set1_pd(x), py = _mm_set1_pd(y), pw2 = _mm_set1_pd(w2), zero = _mm_setzero_pd();
      for (long k = k0; k <= k1; k += 2) {
        const __m128d c = _mm_loadu_pd(uc + k), s = _mm_loadu_pd(us + k), f = _mm_loadu_pd(free_at + k);
        const __m128d along = _mm_add_pd(_mm_mul_pd(px, c), _mm_mul_pd(py, s));
        const __m128d lat = _mm_sub_pd(_mm_mul_pd(px, s), _mm_mul_pd(py, c));
        const __m128d lat2 = _mm_mul_pd(lat, lat);
        const __m128d half_chord = _mm_sqrt_pd(_mm_max_pd(_mm_sub_pd(pw2, lat2), zero));
        const __m128d gap = _mm_max_pd(_mm_sub_pd(along, half_chord), zero);
        const __m128d inside = _mm_and_pd(_mm_cmpgt_pd(along, zero), _mm_cmplt_pd(lat2, pw2));
        const __m128d this_point = _mm_or_pd(_mm_and_pd(inside, gap), _mm_andnot_pd(inside, f));
        _mm_storeu_pd(free_at + k, _mm_min_pd(this_point, f));
      }
      continue;
    }
#else
    (void)lanes;   // one at a time is all there is
#endif
    // Branch-free (which way a test goes is data, not pattern, and a
    // mispredicted branch costs more than the arithmetic): a direction whose
    // corridor the point misses keeps its free distance.
    for (long k = k0; k <= k1; ++k) {
      const double along = x * uc[k] + y * us[k];
      const double lat = x * us[k] - y * uc[k];
      const double lat2 = lat * lat;
      const double half_chord = std::sqrt(std::max(w2 - lat2, 0.0));
      const double gap = std::max(along - half_chord, 0.0);
      const double this_point = along > 0.0 && lat2 < w2 ? gap : free_at[k];
      free_at[k] = std::min(free_at[k], this_point);
    }
  }
  std::copy_n(free_.begin(), std::min(free.size(), count_), free.begin());
}

}  // namespace lost::core
