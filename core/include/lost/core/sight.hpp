#pragma once
// LineOfSight: what the laser says about a point in the robot's frame. A
// point is hidden when it lies within the scan's field of view and the beam
// toward it returned short of it by more than `tolerance_m`: a wall, a shelf
// or a pillar stands between. Anything else (behind the robot, beyond the
// scan's edges, or with no scan at all) is not judged: it counts as clear.
//
// The TrailReader asks it before steering straight for a point that is not a
// crumb (the goal's Place when homing in, a point of a search's circle;
// reading.hpp): a robot steering for a point beyond a wall drives at the wall.
#include <optional>

#include "lost/core/controller.hpp"
#include "lost/core/geometry.hpp"

namespace lost::core {

class LineOfSight {
 public:
  // `scan` must outlive the LineOfSight; `pose` is where it was taken, in the robot's frame.
  LineOfSight(const ScanView& scan, const Pose2& pose, double tolerance_m)
      : scan_(scan), pose_(pose), tolerance_(tolerance_m) {}

  bool clear_to(const Vec2& point) const;

  // Whether the laser sees open floor at `point`: the beam toward it passed
  // it by `margin_m` or more (or returned nothing). Nullopt when the point is
  // not judged (outside the field of view, too near, or no scan).
  std::optional<bool> sees_past(const Vec2& point, double margin_m) const;

 private:
  const ScanView& scan_;
  Pose2 pose_;
  double tolerance_;
};

}  // namespace lost::core
