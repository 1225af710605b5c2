#pragma once
// Parsing of the units users type on command lines and in configs.
#include <string>
#include <string_view>

#include "lost/core/expected.hpp"

namespace lost::core {

enum class UnitError { bad_duration };

// "90s", "20min", "3h", "1.5h", or plain seconds ("45"). Must be > 0 and at most 1000 h.
Expected<double, UnitError> parse_duration(std::string_view text);

}  // namespace lost::core
