#pragma once
// For the file targets: each input becomes a file in this process's own
// scratch folder, since the loaders under test take paths as users give them.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace lost::fuzz {

inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("lost-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// Writes `name` in the scratch folder and returns its path.
inline std::filesystem::path write(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const auto path = scratch() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  return path;
}
inline std::filesystem::path write(const std::string& name, const std::string& text) {
  return write(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

// Crashes (a finding) when an invariant does not hold: abort, not an exception
// that the code under test might catch.
#define LOST_FUZZ_ASSERT(cond)                                                            \
  do {                                                                                    \
    if (!(cond)) {                                                                        \
      std::fprintf(stderr, "fuzz invariant failed: %s (%s:%d)\n", #cond, __FILE__, __LINE__); \
      std::abort();                                                                       \
    }                                                                                     \
  } while (0)

}  // namespace lost::fuzz
