#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "lost/core/flat_index.hpp"

using lost::core::FlatIndex;

namespace {
// A scene of keys the caller keeps: key k has id k, and its hash comes from
// `hash_of`, so a test can make many keys share one hash (or its home slot).
struct Keys {
  std::vector<std::uint64_t> hash_of;   // by id
  std::uint32_t find(const FlatIndex& index, std::uint32_t id) const {
    return index.find(hash_of[id], [&](std::uint32_t other) { return other == id; });
  }
};
}  // namespace

TEST(FlatIndex, AgreesWithAMapThroughInsertsAndErasesWithCollidingHashes) {
  Keys keys;
  std::mt19937_64 rng(5);
  // Few distinct hashes for many keys: long runs of equal tags, and runs
  // that wrap round the end of the slots.
  for (std::uint32_t id = 0; id < 600; ++id) keys.hash_of.push_back(rng() % 40);
  FlatIndex index;
  std::map<std::uint32_t, bool> live;
  for (int step = 0; step < 20000; ++step) {
    const auto id = static_cast<std::uint32_t>(rng() % keys.hash_of.size());
    if (!live[id] && rng() % 3 != 0) {
      index.insert(keys.hash_of[id], id);
      live[id] = true;
    } else {
      index.erase(keys.hash_of[id], [&](std::uint32_t other) { return other == id; });
      live[id] = false;
    }
    std::size_t count = 0;
    for (const auto& [k, in] : live) count += in;
    ASSERT_EQ(index.size(), count);
    const auto probe = static_cast<std::uint32_t>(rng() % keys.hash_of.size());
    ASSERT_EQ(keys.find(index, probe), live[probe] ? probe : FlatIndex::kNone) << "step " << step;
  }
  for (const auto& [id, in] : live) EXPECT_EQ(keys.find(index, id), in ? id : FlatIndex::kNone);
}

TEST(FlatIndex, FindsEveryKeyAfterGrowingAndNoneAfterClear) {
  Keys keys;
  FlatIndex index;
  for (std::uint32_t id = 0; id < 10000; ++id) {
    keys.hash_of.push_back(std::uint64_t{id} * 7919);
    index.insert(keys.hash_of[id], id);
  }
  EXPECT_EQ(index.size(), 10000u);
  for (std::uint32_t id = 0; id < 10000; ++id) ASSERT_EQ(keys.find(index, id), id);
  index.clear();
  EXPECT_EQ(index.size(), 0u);
  EXPECT_EQ(keys.find(index, 42), FlatIndex::kNone);
  index.erase(keys.hash_of[42], [](std::uint32_t) { return true; });   // absent: nothing happens
  EXPECT_EQ(index.size(), 0u);
}
