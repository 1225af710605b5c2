#pragma once
// The one way the loaders read a file a user gives (scenarios, maps and their
// images, agent configs): whole, into memory, or a FileError that names the
// file. It refuses what std::ifstream and yaml-cpp handle badly: a directory
// (yaml-cpp throws on one), a special file that never ends, and a file larger
// than its kind can be.
#include <cstddef>
#include <filesystem>
#include <string>

#include "lost/core/expected.hpp"
#include "lost/sim/map.hpp"

namespace lost::sim {

// `what` names the file's kind in messages ("the scenario file").
core::Expected<std::string, FileError> read_file(const std::filesystem::path& path, const std::string& what,
                                                 std::size_t max_bytes);

}  // namespace lost::sim
