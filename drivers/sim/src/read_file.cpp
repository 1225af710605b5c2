#include "lost/sim/read_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

namespace lost::sim {

core::Expected<std::string, FileError> read_file(const std::filesystem::path& path, const std::string& what,
                                                 std::size_t max_bytes) {
  auto fail = [&](const std::string& message) {
    return core::Error<FileError>{FileError{path.string(), "", message}, {}};
  };
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return fail("cannot open " + what + ": no such file");
  if (std::filesystem::is_directory(status)) return fail("is a directory, not " + what);
  if (!std::filesystem::is_regular_file(status)) return fail("not a regular file, so not " + what);
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return fail("cannot open " + what + ": " + ec.message());
  if (size > max_bytes)
    return fail("too large for " + what + " (" + std::to_string(size) + " bytes; at most " + std::to_string(max_bytes) + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("cannot open " + what + ": " + std::strerror(errno));
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (static_cast<std::size_t>(in.gcount()) != text.size()) return fail("cannot read " + what + " to its end");
  return text;
}

}  // namespace lost::sim
