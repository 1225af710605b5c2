// Fuzz target: trips.csv and status.csv as a restarted monitor reloads them
// (the first byte chooses which). A reload either throws std::runtime_error
// naming the file, or keeps only rows that parse; a trip it keeps is one the
// monitor's check accepts.
#include <stdexcept>

#include "fuzz_files.hpp"
#include "lost/monitor/csv.hpp"
#include "lost/monitor/logs.hpp"
#include "lost/monitor/validate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool trips = data[0] % 2 == 0;
  const auto path = lost::fuzz::write(trips ? "trips.csv" : "status.csv", data + 1, size - 1);
  try {
    if (trips) {
      lost::monitor::TripLog log(path);
      for (const auto& t : log.trips()) LOST_FUZZ_ASSERT(!lost::monitor::check_trip(t));
    } else {
      const auto csv = lost::monitor::read_csv(path, lost::monitor::kStatusHeader);
      for (const auto& r : csv.records) (void)lost::monitor::parse_status(r.fields);
    }
  } catch (const std::runtime_error& e) {
    LOST_FUZZ_ASSERT(std::string(e.what()).find(path.string()) != std::string::npos);
  }
  return 0;
}
