#include "lost/ros2/ros2_params.hpp"

#include <cctype>
#include <cmath>

namespace lost::ros2 {

bool is_ros_name(const std::string& name, bool absolute) {
  std::size_t i = 0;
  if (absolute) {
    if (name.empty() || name[0] != '/') return false;
    i = 1;
  }
  if (i >= name.size() || name.size() > 200) return false;
  bool token_start = true;
  for (; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (c == '/') {
      if (token_start) return false;   // "//" or a leading '/' in a relative name
      token_start = true;
      continue;
    }
    if (!(std::isalnum(c) || c == '_') || c > 127) return false;
    if (token_start && std::isdigit(c)) return false;
    token_start = false;
  }
  return !token_start;   // no trailing '/'
}

std::string dds_topic(const std::string& ns, const std::string& relative) {
  return "rt" + ns + "/" + relative;
}

std::optional<ParamError> check(const Ros2Params& p) {
  auto positive_in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (p.ros_domain < 0 || p.ros_domain > 232) return ParamError{"ros_domain", "must be in [0, 232]"};
  if (!p.ns.empty() && !is_ros_name(p.ns, true))
    return ParamError{"namespace", "'" + p.ns + "' is not a ROS namespace (\"/name\", or \"\" for none)"};
  for (const auto& [key, value] : {std::pair<const char*, const std::string&>{"cmd_vel", p.cmd_vel},
                                   {"odom", p.odom}, {"scan", p.scan}, {"events", p.events}})
    if (!is_ros_name(value, false))
      return ParamError{key, "'" + value + "' is not a relative ROS topic name (letters, digits, '_', joined by '/')"};
  if (!positive_in(p.stale_after_s, 0.05, 60.0)) return ParamError{"stale_after_s", "must be in [0.05, 60]"};
  if (!positive_in(p.max_speed_m_s, 0.01, 10.0)) return ParamError{"max_speed_m_s", "must be in [0.01, 10]"};
  if (!positive_in(p.max_turn_rad_s, 0.01, 20.0)) return ParamError{"max_turn_rad_s", "must be in [0.01, 20]"};
  return std::nullopt;
}

}  // namespace lost::ros2
