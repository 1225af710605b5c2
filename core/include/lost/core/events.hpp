#pragma once
// The task's Events by name. Core structures hold small integer ids; names
// live only at the edges (messages, files, logs).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lost::core {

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
