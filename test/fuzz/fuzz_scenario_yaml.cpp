// Fuzz target: a scenario YAML through load_scenario(), with a small valid map
// beside it (map.yaml, a 20 x 10 m room), so that inputs that name it reach
// the Places, the task and the robots.
#include <string>

#include "fuzz_files.hpp"
#include "lost/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool map = [] {
    std::string pgm = "P5\n40 20\n255\n";
    for (int row = 0; row < 20; ++row)
      for (int col = 0; col < 40; ++col) pgm += (row == 0 || row == 19 || col == 0 || col == 39) ? '\0' : '\xfe';
    lost::fuzz::write("room.pgm", pgm);
    lost::fuzz::write("map.yaml", "image: room.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\n");
    return true;
  }();
  (void)map;
  const auto scenario = lost::sim::load_scenario(lost::fuzz::write("scenario.yaml", data, size));
  if (scenario) {
    LOST_FUZZ_ASSERT(!scenario->task.empty() && !scenario->robots.empty());
    for (const auto& r : scenario->robots) LOST_FUZZ_ASSERT(lost::core::is_plain_name(r.name));
  } else {
    LOST_FUZZ_ASSERT(!scenario.error().code.message.empty());
  }
  return 0;
}
