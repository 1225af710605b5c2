#pragma once
// The one command-line behaviour of every LOST tool: --help and --version
// print and exit 0; a bad argument is one line, "PROG: error: ...", and exit 2.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <string>

namespace lost::common {

// Prints "PROG: error: MESSAGE" on stderr; returns the exit code 2.
inline int usage_error(const char* prog, const std::string& message) {
  std::fprintf(stderr, "%s: error: %s\n", prog, message.c_str());
  return 2;
}

// A CLI11 check from a predicate: a value it refuses is "'VALUE' is not WHAT".
template <class Accepts>   // bool(const std::string&), or anything a std::string converts to
CLI::Validator validator_from(Accepts accepts, const std::string& what) {
  return CLI::Validator(
      [accepts, what](std::string& value) { return accepts(value) ? std::string() : "'" + value + "' is not " + what; },
      "", what);
}

// The exit code when the tool must stop now (help, or a bad argument); nothing to go on.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const char* prog) {
  app.set_version_flag("--version", std::string(prog) + " " + LOST_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return usage_error(prog, e.what());
  }
  return std::nullopt;
}

}  // namespace lost::common
