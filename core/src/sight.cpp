#include "lost/core/sight.hpp"

#include <cmath>
#include <limits>
#include <optional>

namespace lost::core {

namespace {
struct Beam {
  double range;      // +inf for no return (inf, NaN, 0 or at range_max): nothing within the laser's reach
  double distance;   // to the point
};

// The beam toward `point`, or none when the point is not judged.
std::optional<Beam> beam_toward(const ScanView& scan, const Pose2& pose, const Vec2& point, double near_m) {
  if (scan.ranges.empty() || !(scan.angle_increment > 0.0)) return std::nullopt;
  const Vec2 to = point - pose.position;
  const double distance = to.norm();
  if (distance <= near_m) return std::nullopt;
  const double bearing = wrap_angle(std::atan2(to.y(), to.x()) - pose.theta);
  const double beam = std::round((bearing - scan.angle_min) / scan.angle_increment);
  if (beam < 0.0 || beam >= static_cast<double>(scan.ranges.size())) return std::nullopt;
  const double r = scan.ranges[static_cast<std::size_t>(beam)];
  const bool no_return = !std::isfinite(r) || r <= 0.0 || r >= scan.range_max;
  return Beam{no_return ? std::numeric_limits<double>::infinity() : r, distance};
}
}  // namespace

bool LineOfSight::clear_to(const Vec2& point) const {
  const auto beam = beam_toward(scan_, pose_, point, tolerance_);
  return !beam || beam->range + tolerance_ >= beam->distance;
}

std::optional<bool> LineOfSight::sees_past(const Vec2& point, double margin_m) const {
  const auto beam = beam_toward(scan_, pose_, point, tolerance_);
  if (!beam) return std::nullopt;
  return beam->range >= beam->distance + margin_m;
}

}  // namespace lost::core
