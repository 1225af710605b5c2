#pragma once
// Checking the keys of the YAML files users write (scenarios, agent configs):
// loaders throw KeyError inside and turn it into a FileError at their boundary.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <string>

#include "lost/core/events.hpp"

namespace lost::sim::yaml {

struct KeyError {
  std::string field, message;
};

// "where.key", or "key" at the top level.
inline std::string field_name(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

// A mapping's key as text; KeyError when it is a sequence or a mapping
// (`[]: 1` is valid YAML, and as<std::string>() throws on it).
inline std::string key_name(const YAML::Node& key, const std::string& where) {
  if (!key.IsScalar()) throw KeyError{where, "has a key that is not a name"};
  return key.Scalar();
}

// Throws KeyError naming the first key of `node` not in `keys`.
inline void only_keys(const YAML::Node& node, const std::string& where, std::initializer_list<const char*> keys) {
  if (!node.IsMap()) throw KeyError{where, "expected a mapping"};
  for (const auto& kv : node) {
    const auto key = key_name(kv.first, where);
    if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
      throw KeyError{field_name(where, key), "unknown key"};
  }
}

// node[key] as a T, or fallback when absent; KeyError "has the wrong type" otherwise.
template <class T>
T value(const YAML::Node& node, const char* key, const std::string& where, T fallback) {
  const YAML::Node n = node[key];
  if (!n) return fallback;
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw KeyError{field_name(where, key), "has the wrong type"};
  }
}

// "[lo, hi]" as a user writes them: [0, 232], [0.01, 360].
inline std::string range_text(double lo, double hi) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%g, %g]", lo, hi);
  return buf;
}

// A finite number in [lo, hi], or fallback when absent.
inline double bounded(const YAML::Node& node, const char* key, const std::string& where, double fallback, double lo,
                      double hi) {
  const double v = value<double>(node, key, where, fallback);
  if (!std::isfinite(v) || v < lo || v > hi) throw KeyError{field_name(where, key), "must be in " + range_text(lo, hi)};
  return v;
}

// A finite number; `required` (no fallback) makes an absent key an error.
inline double number(const YAML::Node& node, const char* key, const std::string& where, std::optional<double> fallback) {
  if (!node[key] && !fallback) throw KeyError{field_name(where, key), "missing"};
  const double v = value<double>(node, key, where, fallback.value_or(0.0));
  if (!std::isfinite(v)) throw KeyError{field_name(where, key), "expected a finite number"};
  return v;
}

// A name that goes on the wire (robots, Events): core::is_plain_name. With a
// fallback an absent key gives it, and `allow_empty` lets "" through.
inline std::string plain_name(const YAML::Node& node, const char* key, const std::string& where,
                              std::optional<std::string> fallback = std::nullopt, bool allow_empty = false) {
  const YAML::Node n = node[key];
  if (!n) {
    if (!fallback) throw KeyError{field_name(where, key), "missing"};
    return *fallback;
  }
  if (!n.IsScalar()) throw KeyError{field_name(where, key), "expected a name"};
  const auto s = n.as<std::string>();
  if (s.empty() && allow_empty) return s;
  if (!core::is_plain_name(s)) throw KeyError{field_name(where, key), "must be 1 to 32 letters, digits, '_', '-' or '.'"};
  return s;
}

// A whole number in [lo, hi], read as a number first so that 2.5 or -1 is an
// error that names the key rather than a wrapped or truncated count.
inline std::size_t whole(const YAML::Node& node, const char* key, const std::string& where, std::size_t fallback,
                         std::size_t lo, std::size_t hi) {
  const double v = bounded(node, key, where, static_cast<double>(fallback), static_cast<double>(lo), static_cast<double>(hi));
  if (v != std::floor(v)) throw KeyError{field_name(where, key), "must be a whole number"};
  return static_cast<std::size_t>(v);
}

}  // namespace lost::sim::yaml
