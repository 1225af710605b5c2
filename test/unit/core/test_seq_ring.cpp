#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <limits>
#include <random>
#include <vector>

#include "lost/core/seq_ring.hpp"

using lost::core::SeqRing;

TEST(SeqRing, NumbersAreFirstInFirstOutAcrossBlocksAndAgreeWithADeque) {
  SeqRing<int, 2> ring;   // blocks of 4: every few pushes crosses one
  std::deque<std::pair<std::uint32_t, int>> model;
  std::mt19937 rng(3);
  for (int i = 0; i < 5000; ++i) {
    if (model.empty() || rng() % 3 != 0) {
      model.emplace_back(ring.push_back(i), i);
    } else {
      ring.pop_front();
      model.pop_front();
    }
    ASSERT_EQ(ring.size(), model.size());
    if (model.empty()) continue;
    ASSERT_EQ(ring.front_seq(), model.front().first);
    ASSERT_EQ(ring.front(), model.front().second);
    const auto& probe = model[rng() % model.size()];
    ASSERT_EQ(ring.at(probe.first), probe.second);
  }
  for (std::size_t k = 1; k < model.size(); ++k) EXPECT_EQ(model[k].first, model[k - 1].first + 1);
}

TEST(SeqRing, NumbersWrapPastTwoToTheThirtySecond) {
  SeqRing<int, 2> ring(std::numeric_limits<std::uint32_t>::max() - 5);
  std::vector<std::uint32_t> seqs;
  for (int i = 0; i < 12; ++i) seqs.push_back(ring.push_back(i));
  EXPECT_EQ(seqs[6], 0u);   // wrapped
  for (int i = 0; i < 12; ++i) EXPECT_EQ(ring.at(seqs[i]), i);
  for (int i = 0; i < 8; ++i) ring.pop_front();
  EXPECT_EQ(ring.front_seq(), 2u);
  EXPECT_EQ(ring.at(seqs[11]), 11);
}

TEST(SeqRing, ACopyIsItsOwn) {
  SeqRing<double, 2> ring;
  std::uint32_t last = 0;
  for (int i = 0; i < 10; ++i) last = ring.push_back(i);
  SeqRing<double, 2> copy = ring;
  ring.pop_front();
  ring.at(last) = -1.0;
  EXPECT_EQ(copy.size(), 10u);
  EXPECT_EQ(copy.front(), 0.0);
  EXPECT_EQ(copy.at(last), 9.0);
  EXPECT_EQ(ring.at(last), -1.0);
}
