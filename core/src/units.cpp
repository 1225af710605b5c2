#include "lost/core/units.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <string>

namespace lost::core {

Expected<double, UnitError> parse_duration(std::string_view text) {
  auto bad = [&](const std::string& why) {
    return Error<UnitError>{UnitError::bad_duration,
                            "bad duration '" + std::string(text) + "': " + why + " (use e.g. 90s, 20min, 1h30m, 3h)"};
  };
  if (text.empty()) return bad("empty");
  struct Unit {
    std::string_view name;
    double seconds;
  };
  constexpr Unit kUnits[] = {{"h", 3600.0}, {"min", 60.0}, {"m", 60.0}, {"s", 1.0}, {"ms", 0.001}};
  constexpr int kRank[] = {0, 1, 1, 2, 3};   // each part's unit must be smaller than the one before
  double total = 0.0;
  int last_rank = -1;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t start = i;
    while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.')) ++i;
    const std::string number(text.substr(start, i - start));
    if (number.empty()) return bad("expected a number at '" + std::string(text.substr(start)) + "'");
    if (std::count(number.begin(), number.end(), '.') > 1 || number == ".") return bad("'" + number + "' is not a number");
    const std::size_t unit_start = i;
    while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]))) ++i;
    const std::string_view unit = text.substr(unit_start, i - unit_start);
    double scale = 0.0;
    int rank = 0;
    if (unit.empty()) {
      if (i != text.size() || start != 0) return bad("a number without a unit must stand alone");
      scale = 1.0;
      rank = 2;
    } else {
      for (std::size_t k = 0; k < std::size(kUnits); ++k)
        if (kUnits[k].name == unit) {
          scale = kUnits[k].seconds;
          rank = kRank[k];
        }
      if (scale == 0.0) return bad("unknown unit '" + std::string(unit) + "'");
    }
    if (rank <= last_rank) return bad("units must go from larger to smaller, each once");
    last_rank = rank;
    total += std::strtod(number.c_str(), nullptr) * scale;
  }
  if (!std::isfinite(total) || !(total > 0.0)) return bad("must be > 0");
  if (total > 1000.0 * 3600.0) return bad("longer than 1000 h");
  return total;
}

}  // namespace lost::core
