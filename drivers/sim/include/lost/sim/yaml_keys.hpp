#pragma once
// Checking the keys of the YAML files users write (scenarios, agent configs):
// loaders throw KeyError inside and turn it into a FileError at their boundary.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <initializer_list>
#include <string>

namespace lost::sim::yaml {

struct KeyError {
  std::string field, message;
};

// "where.key", or "key" at the top level.
inline std::string field_name(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

// Throws KeyError naming the first key of `node` not in `keys`.
inline void only_keys(const YAML::Node& node, const std::string& where, std::initializer_list<const char*> keys) {
  if (!node.IsMap()) throw KeyError{where, "expected a mapping"};
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
      throw KeyError{field_name(where, key), "unknown key"};
  }
}

}  // namespace lost::sim::yaml
