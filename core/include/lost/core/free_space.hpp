#pragma once
// CorridorFan: how far a robot can drive along each of a fan of directions.
// For direction k, the free distance is how far a corridor of half-width w
// runs from the robot before one of a scan's points enters it. The
// controller (controller.hpp) asks this of every scan, so it is the
// simulator's hottest loop:
//
//   CorridorFan fan(bearings, step);                          // once
//   fan.free_distances(points, w, exact_within, cap, free);   // every scan
//
// A point at range r can only enter the corridors of directions within
// asin(w / r) of its own bearing. Its tangent, w / sqrt(r^2 - w^2), bounds
// that from above without an asin; the test of each corridor is exact, so
// the wider span changes nothing, and the tangent's excess over the angle
// (at least its cube over 3) dwarfs any rounding of the span. A point beyond
// exact_within + w leaves every corridor free at least that far, so it is
// skipped: a free distance is exact below exact_within, and beyond it says
// only so. Where the CPU has AVX, four directions are judged side by side,
// and two where the build has SSE2; the one-at-a-time way gives the same
// distances to the bit (the same operations in the same order) and is what
// other machines run.
#include <cstddef>
#include <span>
#include <vector>

namespace lost::core {

// Scan points in the robot frame, and each one's bearing counted in the fan's
// steps from its first direction (CorridorFan::steps_from_first). The arrays
// are room for points, of which the first `size` are the points: a scan's
// points are written at `size` whether they count or not, and counted after,
// so a beam's test is arithmetic, not a branch (controller.cpp).
struct FanPoints {
  std::vector<double> x, y, steps;
  std::size_t size = 0;
  void make_room(std::size_t n) {
    if (x.size() >= n) return;
    x.resize(n);
    y.resize(n);
    steps.resize(n);
  }
  void push_back(double px, double py, double step) {
    make_room(size + 1);
    x[size] = px;
    y[size] = py;
    steps[size] = step;
    ++size;
  }
};

class CorridorFan {
 public:
  // four: AVX where the CPU has it, else as two; two: SSE2 where the build has it, else one.
  enum class Lanes { one, two, four };

  // The fan's directions (rad, robot frame), rising about `step` apart.
  CorridorFan(std::span<const double> bearings, double step);

  double steps_from_first(double bearing) const { return (bearing - first_) / step_; }

  // free[k] (one per direction): the free distance along direction k,
  // at most `cap`, for a corridor of half-width `w`.
  void free_distances(const FanPoints& points, double w, double exact_within, double cap, std::span<double> free,
                      Lanes lanes = Lanes::four);

 private:
  double first_, step_;
  std::size_t count_;
  // The directions as unit vectors, then zeros: spans are judged two at a
  // time, and a zero direction puts no point ahead of the robot.
  std::vector<double> cos_, sin_;
  std::vector<double> free_;   // free distances as found, run on past the last direction
  bool avx_;                   // the CPU runs four lanes
};

}  // namespace lost::core
