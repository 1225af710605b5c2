#pragma once
// The task's Events by name. Core structures hold small integer ids; names
// live only at the edges (messages, files, logs).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lost::core {

// A robot or Event name that every log, file and table can carry unquoted:
// 1 to 32 characters of letters, digits, '_', '-' and '.'.
constexpr bool is_plain_name(std::string_view name) {
  if (name.empty() || name.size() > 32) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

using EventId = std::uint16_t;

class EventSet {
 public:
  EventSet() = default;
  explicit EventSet(std::vector<std::string> names) : names_(std::move(names)) {}

  // The id of `name`, or nothing when the team's task has no such Event.
  std::optional<EventId> find(std::string_view name) const {
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == name) return static_cast<EventId>(i);
    return std::nullopt;
  }
  // Adds `name` if new; returns its id.
  EventId intern(std::string_view name) {
    if (auto id = find(name)) return *id;
    names_.emplace_back(name);
    return static_cast<EventId>(names_.size() - 1);
  }
  const std::string& name(EventId id) const { return names_.at(id); }
  std::size_t size() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
};

}  // namespace lost::core
