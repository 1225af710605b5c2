#pragma once
// A robot's trip index, kept across restarts in one small file, so that
// (robot, index) stays unique on lost/trip for the robot's whole service life
// (lost-monitor keys its trip log by it). Without a file it starts at 0.
#include <cstdint>
#include <filesystem>

namespace lost::agent {

class TripCounter {
 public:
  // Reads the file if it exists. Throws std::runtime_error naming the file
  // when it cannot be read or does not hold one index.
  explicit TripCounter(std::filesystem::path file = {});
  std::uint32_t next() const { return next_; }
  // Counts a trip; the file (written through a rename) has the new index before this returns.
  void advance();

 private:
  std::filesystem::path file_;
  std::uint32_t next_ = 0;
};

}  // namespace lost::agent
