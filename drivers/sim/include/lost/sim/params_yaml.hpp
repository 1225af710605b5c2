#pragma once
// The parameters a user tunes for a building, as YAML sections: `lost:`
// (core::LostParams), `controller:` (core::ControllerParams; angles as
// NAME_deg, in degrees), `reading:` (core::ReadingParams) and `compass:`
// (core::CompassParams). Every key is
// the member's name and optional: each read starts from `base` and sets only
// the keys the section gives, each range-checked. Both the agent config and
// the scenario read them with these functions; docs/agent.md lists every key
// with its default and range.
//
// Throws yaml::KeyError naming the key ("controller.keep_right").
#include <yaml-cpp/yaml.h>

#include <string>

#include "lost/core/agent.hpp"

namespace lost::sim {

core::LostParams read_lost_params(const YAML::Node& section, core::LostParams base = {});
core::ControllerParams read_controller_params(const YAML::Node& section, core::ControllerParams base = {});
core::ReadingParams read_reading_params(const YAML::Node& section, core::ReadingParams base = {});
core::CompassParams read_compass_params(const YAML::Node& section, core::CompassParams base = {});

// One key of one section from a command line, "lost.decay_s=720", set as
// the YAML `lost: {decay_s: 720}` would set it over what the params hold.
// Throws yaml::KeyError naming the setting.
void apply_setting(const std::string& setting, core::LostParams& lost, core::ControllerParams& controller,
                   core::ReadingParams& reading, core::CompassParams& compass);

}  // namespace lost::sim
