#pragma once
// A process's rejections, told to its log as a digest: at most once an
// interval, one line for each reason whose count grew since the last line,
// never a line per sample. A flood of hostile samples then costs the journal
// a few lines, and the counts stay exact.
//
//   RejectionDigest digest(10.0);
//   for (const auto& line : digest.lines(now_s, counts)) spdlog::warn("{}", line);
//
// Time is a parameter (any monotonic clock, in seconds); counts are totals
// since the process started, by reason ("trail/non_finite").
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace lost::common {

using RejectionTotals = std::map<std::string, std::uint64_t>;

class RejectionDigest {
 public:
  explicit RejectionDigest(double interval_s = 10.0) : interval_s_(interval_s) {}

  // "rejected 1234 samples as trail/non_finite in the last 10 s (5678 since start)",
  // one per grown reason; none before `interval_s` has passed since the last lines.
  std::vector<std::string> lines(double now_s, const RejectionTotals& totals);

 private:
  double interval_s_;
  double last_s_ = 0.0;
  bool started_ = false;
  RejectionTotals told_;   // the totals as of the last lines
};

}  // namespace lost::common
