#include "lost/common/rejection_digest.hpp"

#include <cmath>

namespace lost::common {

std::vector<std::string> RejectionDigest::lines(double now_s, const RejectionTotals& totals) {
  if (!started_) {   // the interval runs from the first call
    started_ = true;
    last_s_ = now_s;
  }
  std::vector<std::string> out;
  if (now_s - last_s_ < interval_s_) return out;
  for (const auto& [reason, total] : totals) {
    const std::uint64_t before = told_.count(reason) ? told_.at(reason) : 0;
    if (total <= before) continue;
    out.push_back("rejected " + std::to_string(total - before) + " samples as " + reason + " in the last " +
                  std::to_string(std::lround(now_s - last_s_)) + " s (" + std::to_string(total) + " since start)");
  }
  told_ = totals;
  last_s_ = now_s;
  return out;
}

}  // namespace lost::common
