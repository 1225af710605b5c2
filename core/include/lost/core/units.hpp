#pragma once
// Parsing of the units users type on command lines and in configs.
#include <string>
#include <string_view>

#include "lost/core/expected.hpp"

namespace lost::core {

enum class UnitError { bad_duration };

// The one duration grammar of every tool: parts of NUMBER UNIT, largest unit
// first, no spaces, units ms, s, m or min, h ("90s", "20min", "1h30m",
// "1.5h", "500ms"); a bare number is seconds ("45"). More than 0, at most
// 1000 h. deploy/lost-team implements the same; test/data/durations.txt
// holds the cases both must answer alike.
Expected<double, UnitError> parse_duration(std::string_view text);

}  // namespace lost::core
