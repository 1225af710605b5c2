#pragma once
// The one way the loaders read a file users give (scenarios, maps and their
// images, agent configs): whole, into memory, with a FileError naming the file
// for what std::ifstream and yaml-cpp would otherwise abort or mislead on, such
// as a directory (reading one throws inside yaml-cpp), a special file that
// never ends, or a file too large for what it claims to be.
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
