// Fuzz target: a map_server YAML through load_map(), its image a small valid
// PGM beside it (img.pgm), so that inputs that name it reach the whole loader.
#include "fuzz_files.hpp"
#include "lost/sim/map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool image = [] {
    lost::fuzz::write("img.pgm", "P2\n4 3\n255\n0 0 0 0\n255 128 255 255\n255 255 255 255\n");
    return true;
  }();
  (void)image;
  const auto map = lost::sim::load_map(lost::fuzz::write("map.yaml", data, size));
  if (map) {
    LOST_FUZZ_ASSERT(map->width() > 0 && map->height() > 0 && map->resolution() > 0.0);
  } else {
    LOST_FUZZ_ASSERT(map.error().code.file.find("map.yaml") != std::string::npos);
  }
  return 0;
}
