#include <gtest/gtest.h>

#include "lost/common/rejection_digest.hpp"

using lost::common::RejectionDigest;
using lost::common::RejectionTotals;

// A flood of 100000 rejections in ten seconds is one line per reason, once
// the interval is over; a reason that did not grow says nothing.
TEST(RejectionDigest, SaysEachGrownReasonOnceAnInterval) {
  RejectionDigest digest(10.0);
  RejectionTotals totals;
  EXPECT_TRUE(digest.lines(0.0, totals).empty());
  for (int i = 1; i < 100; ++i) {
    totals["trail/non_finite"] += 1000;
    if (i == 50) totals["trip/forged_sender"] = 3;
    const auto lines = digest.lines(i * 0.1, totals);
    EXPECT_TRUE(lines.empty()) << "at " << i * 0.1 << " s: " << lines.front();
  }
  totals["trail/non_finite"] += 1000;
  auto lines = digest.lines(10.0, totals);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "rejected 100000 samples as trail/non_finite in the last 10 s (100000 since start)");
  EXPECT_EQ(lines[1], "rejected 3 samples as trip/forged_sender in the last 10 s (3 since start)");
  totals["trail/non_finite"] += 7;
  EXPECT_TRUE(digest.lines(19.0, totals).empty());
  lines = digest.lines(21.0, totals);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "rejected 7 samples as trail/non_finite in the last 11 s (100007 since start)");
  EXPECT_TRUE(digest.lines(40.0, totals).empty());   // nothing grew
}
