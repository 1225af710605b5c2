#include "lost/core/sight.hpp"

#include <cmath>

namespace lost::core {

bool LineOfSight::clear_to(const Vec2& point) const {
  if (scan_.ranges.empty() || !(scan_.angle_increment > 0.0)) return true;
  const Vec2 to = point - pose_.position;
  const double distance = to.norm();
  if (distance <= tolerance_) return true;
  const double bearing = wrap_angle(std::atan2(to.y(), to.x()) - pose_.theta);
  const double beam = std::round((bearing - scan_.angle_min) / scan_.angle_increment);
  if (beam < 0.0 || beam >= static_cast<double>(scan_.ranges.size())) return true;
  const double r = scan_.ranges[static_cast<std::size_t>(beam)];
  // No return (inf, NaN, 0 or at range_max): nothing in the way within the laser's reach.
  if (!std::isfinite(r) || r <= 0.0 || r >= scan_.range_max) return true;
  return r + tolerance_ >= distance;
}

}  // namespace lost::core
