#pragma once
// Whole-file output that a reader never sees half-written.
#include <filesystem>
#include <string>

namespace lost::common {

// Writes `content` to `path` through a temporary name and a rename. Throws
// std::runtime_error naming the file on failure.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

}  // namespace lost::common
