// Fuzz target: a map's image, P5 (8 or 16 bits) or P2, through parse_pgm().
// An image it accepts has the size its header claims and a pixel for every cell.
#include <string>

#include "fuzz_files.hpp"
#include "lost/sim/map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const auto img = lost::sim::parse_pgm(bytes, "fuzz.pgm");
  if (img) {
    LOST_FUZZ_ASSERT(img->width > 0 && img->height > 0);
    LOST_FUZZ_ASSERT(img->pixels.size() == static_cast<std::size_t>(img->width) * static_cast<std::size_t>(img->height));
  } else {
    LOST_FUZZ_ASSERT(!img.error().code.message.empty());
  }
  return 0;
}
