#include "lost/core/units.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

namespace lost::core {

Expected<double, UnitError> parse_duration(std::string_view text) {
  auto bad = [&](const std::string& why) {
    return Error<UnitError>{UnitError::bad_duration,
                            "bad duration '" + std::string(text) + "': " + why + " (use e.g. 90s, 20min, 3h)"};
  };
  if (text.empty()) return bad("empty");
  std::size_t split = text.size();
  while (split > 0 && std::isalpha(static_cast<unsigned char>(text[split - 1]))) --split;
  const std::string number(text.substr(0, split));
  const std::string_view unit = text.substr(split);
  double scale = 0.0;
  if (unit.empty() || unit == "s") scale = 1.0;
  else if (unit == "min" || unit == "m") scale = 60.0;
  else if (unit == "h") scale = 3600.0;
  else return bad("unknown unit '" + std::string(unit) + "'");
  if (number.empty()) return bad("no number");
  char* end = nullptr;
  const double v = std::strtod(number.c_str(), &end);
  if (end != number.c_str() + number.size() || !std::isfinite(v)) return bad("not a number");
  const double seconds = v * scale;
  if (!(seconds > 0.0)) return bad("must be > 0");
  if (seconds > 1000.0 * 3600.0) return bad("longer than 1000 h");
  return seconds;
}

}  // namespace lost::core
