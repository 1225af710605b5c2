#include "lost/sim/params_yaml.hpp"

#include <algorithm>
#include <vector>

#include "lost/sim/yaml_keys.hpp"

namespace lost::sim {

namespace {
using yaml::bounded;
using yaml::KeyError;
using yaml::only_keys;
using yaml::value;
using yaml::whole;

// One tunable number or switch of a parameter struct, as a YAML key. A
// number's YAML value times `scale` is the member (degrees to radians for
// keys ending _deg).
template <class P>
struct Field {
  const char* key;
  double P::*number = nullptr;
  bool P::*flag = nullptr;
  double lo = 0.0, hi = 0.0, scale = 1.0;
};
template <class P>
Field<P> num(const char* key, double P::*m, double lo, double hi, double scale = 1.0) {
  return Field<P>{key, m, nullptr, lo, hi, scale};
}
template <class P>
Field<P> flag(const char* key, bool P::*m) {
  return Field<P>{key, nullptr, m, 0.0, 0.0, 1.0};
}

// Reads the keys `node` gives onto `p`; the others keep their values.
template <class P>
void read_fields(const YAML::Node& node, const std::string& where, const std::vector<Field<P>>& fields, P& p) {
  if (!node.IsMap()) throw KeyError{where, "expected a mapping"};
  for (const auto& kv : node) {
    const auto key = yaml::key_name(kv.first, where);
    const auto f = std::find_if(fields.begin(), fields.end(), [&](const Field<P>& x) { return key == x.key; });
    if (f == fields.end()) throw KeyError{where + "." + key, "unknown key"};
    if (f->flag != nullptr)
      p.*(f->flag) = value<bool>(node, f->key, where, p.*(f->flag));
    else
      p.*(f->number) = bounded(node, f->key, where, p.*(f->number) / f->scale, f->lo, f->hi) * f->scale;
  }
}

}  // namespace

core::LostParams read_lost_params(const YAML::Node& l, core::LostParams p) {
  only_keys(l, "lost", {"crumb_period_s", "decay_s", "read_radius_m", "min_move_m", "crumb_per_event", "policy",
                        "reanchor", "calibrate_drift", "recalibrate_path", "place_mean_visits", "drift_from_team",
                        "explore_by_team_goal", "explore_to_team_trail", "max_drift_deg_per_min",
                        "max_trail_crumbs"});
  p.crumb_period_s = bounded(l, "crumb_period_s", "lost", p.crumb_period_s, 0.1, 3600);
  p.decay_s = bounded(l, "decay_s", "lost", p.decay_s, 1, 86400);
  p.read_radius_m = bounded(l, "read_radius_m", "lost", p.read_radius_m, 0.1, 100);
  p.min_move_m = bounded(l, "min_move_m", "lost", p.min_move_m, 0, 100);
  p.crumb_per_event = value<bool>(l, "crumb_per_event", "lost", p.crumb_per_event);
  const auto policy = value<std::string>(l, "policy", "lost", std::string(core::to_string(p.policy)));
  const auto parsed = core::merge_policy_from_string(policy);
  if (!parsed) throw KeyError{"lost.policy", "'" + policy + "' is not optimistic, pessimistic or none"};
  p.policy = *parsed;
  p.reanchor = value<bool>(l, "reanchor", "lost", p.reanchor);
  p.calibrate_drift = value<bool>(l, "calibrate_drift", "lost", p.calibrate_drift);
  p.recalibrate_path = value<bool>(l, "recalibrate_path", "lost", p.recalibrate_path);
  p.place_mean_visits = whole(l, "place_mean_visits", "lost", p.place_mean_visits, 1, 1000);
  p.drift_from_team = value<bool>(l, "drift_from_team", "lost", p.drift_from_team);
  p.explore_by_team_goal = value<bool>(l, "explore_by_team_goal", "lost", p.explore_by_team_goal);
  p.explore_to_team_trail = value<bool>(l, "explore_to_team_trail", "lost", p.explore_to_team_trail);
  p.max_drift_deg_per_min = bounded(l, "max_drift_deg_per_min", "lost", p.max_drift_deg_per_min, 0.01, 360);
  p.max_trail_crumbs = whole(l, "max_trail_crumbs", "lost", p.max_trail_crumbs, 1000, core::Trail::kMaxCrumbs);
  return p;
}

core::ControllerParams read_controller_params(const YAML::Node& node, core::ControllerParams p) {
  using C = core::ControllerParams;
  const double deg = core::deg_to_rad(1.0);
  static const std::vector<Field<C>> fields = {
      num("cruise_speed", &C::cruise_speed, 0.01, 5.0),
      num("max_turn_rate", &C::max_turn_rate, 0.05, 10.0),
      num("full_speed_bearing_deg", &C::full_speed_bearing, 0.0, 90.0, deg),
      num("stop_bearing_deg", &C::stop_bearing, 1.0, 180.0, deg),
      num("body_radius", &C::body_radius, 0.05, 2.0),
      num("path_margin", &C::path_margin, 0.0, 1.0),
      num("open_distance", &C::open_distance, 0.2, 20.0),
      num("open_hysteresis", &C::open_hysteresis, 0.0, 5.0),
      num("dead_end_distance", &C::dead_end_distance, 0.1, 5.0),
      num("panic_gap", &C::panic_gap, 0.0, 1.0),
      num("clear_gap", &C::clear_gap, 0.0, 2.0),
      num("wall_keep", &C::wall_keep, 0.0, 5.0),
      num("behind_angle_deg", &C::behind_angle, 30.0, 180.0, deg),
      num("explore_commit_s", &C::explore_commit_s, 0.0, 600.0),
      num("circling_turns", &C::circling_turns, 0.0, 100.0),
      num("circling_window_s", &C::circling_window_s, 1.0, 3600.0),
      flag("explore_by_memory", &C::explore_by_memory),
      num("explore_toward_goal", &C::explore_toward_goal, 0.0, 1.0),
      num("explore_look_ahead", &C::explore_look_ahead, 0.1, 20.0),
      num("explore_same_visit_s", &C::explore_same_visit_s, 0.0, 600.0),
      num("stuck_time_s", &C::stuck_time_s, 0.5, 600.0),
      num("hint_min_distance", &C::hint_min_distance, 0.0, 5.0),
      num("turn_done_angle_deg", &C::turn_done_angle, 1.0, 180.0, deg),
      num("blocked_hint_s", &C::blocked_hint_s, 0.0, 600.0),
      num("detour_free", &C::detour_free, 0.1, 5.0),
      num("pass_clearance", &C::pass_clearance, 0.0, 5.0),
      num("pass_look_ahead", &C::pass_look_ahead, 0.0, 20.0),
      num("keep_right", &C::keep_right, 0.0, 5.0),
      num("detour_max_s", &C::detour_max_s, 0.0, 600.0),
  };
  read_fields(node, "controller", fields, p);
  if (!(p.stop_bearing > p.full_speed_bearing))
    throw KeyError{"controller.stop_bearing_deg", "must be more than controller.full_speed_bearing_deg"};
  return p;
}

core::ReadingParams read_reading_params(const YAML::Node& node, core::ReadingParams p) {
  using R = core::ReadingParams;
  static const std::vector<Field<R>> fields = {
      num("reach_radius_m", &R::reach_radius_m, 0.05, 10.0),
      num("forget_distance_m", &R::forget_distance_m, 0.1, 100.0),
      num("forget_after_s", &R::forget_after_s, 1.0, 3600.0),
      num("goal_d_s", &R::goal_d_s, 0.0, 3600.0),
      num("search_s", &R::search_s, 0.0, 3600.0),
      num("stuck_after_s", &R::stuck_after_s, 1.0, 3600.0),
      num("still_after_s", &R::still_after_s, 1.0, 3600.0),
      num("still_radius_m", &R::still_radius_m, 0.1, 50.0),
      num("meeting_radius_m", &R::meeting_radius_m, 0.0, 50.0),
      num("circle_radius_m", &R::circle_radius_m, 0.0, 20.0),
      num("circle_leg_s", &R::circle_leg_s, 1.0, 600.0),
      num("home_in_m", &R::home_in_m, 0.0, 50.0),
      num("open_floor_m", &R::open_floor_m, 0.0, 20.0),
      num("open_floor_share", &R::open_floor_share, 0.0, 1.0),
      num("sight_tolerance_m", &R::sight_tolerance_m, 0.0, 10.0),
      num("look_ahead_m", &R::look_ahead_m, 0.0, 20.0),
      num("look_ahead_chord_m", &R::look_ahead_chord_m, 0.0, 10.0),
      num("open_look_ahead_m", &R::open_look_ahead_m, 0.0, 20.0),
  };
  read_fields(node, "reading", fields, p);
  return p;
}

core::CompassParams read_compass_params(const YAML::Node& node, core::CompassParams p) {
  using C = core::CompassParams;
  const double deg = core::deg_to_rad(1.0);
  static const std::vector<Field<C>> fields = {
      flag("enabled", &C::enabled),
      num("period_s", &C::period_s, 0.0, 3600.0),
      num("gain", &C::gain, 0.0, 1.0),
      num("window_deg", &C::window_rad, 0.5, 44.0, deg),
      num("min_wall_m", &C::min_wall_m, 0.1, 100.0),
      num("min_share", &C::min_share, 0.0, 1.0),
      num("max_spread_deg", &C::max_spread_rad, 0.1, 45.0, deg),
      num("segment_m", &C::segment_m, 0.1, 10.0),
      num("max_residual_m", &C::max_residual_m, 0.001, 1.0),
      num("max_turn_rad_s", &C::max_turn_rad_s, 0.0, 100.0),
      num("rate_window_s", &C::rate_window_s, 0.0, 86400.0),
  };
  read_fields(node, "compass", fields, p);
  return p;
}

void apply_setting(const std::string& setting, core::LostParams& lost, core::ControllerParams& controller,
                   core::ReadingParams& reading, core::CompassParams& compass) {
  const auto eq = setting.find('=');
  const auto dot = setting.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || eq == dot + 1)
    throw yaml::KeyError{setting, "expected SECTION.KEY=VALUE, e.g. lost.decay_s=720"};
  const std::string section = setting.substr(0, dot), key = setting.substr(dot + 1, eq - dot - 1);
  YAML::Node node;
  try {
    node[key] = YAML::Load(setting.substr(eq + 1));
  } catch (const YAML::Exception&) {
    throw yaml::KeyError{setting, "the value is not a YAML scalar"};
  }
  if (!node[key].IsScalar()) throw yaml::KeyError{setting, "the value is not a YAML scalar"};
  if (section == "lost") lost = read_lost_params(node, lost);
  else if (section == "controller") controller = read_controller_params(node, controller);
  else if (section == "reading") reading = read_reading_params(node, reading);
  else if (section == "compass") compass = read_compass_params(node, compass);
  else throw yaml::KeyError{section, "unknown section (lost, controller, reading or compass)"};
}

}  // namespace lost::sim
