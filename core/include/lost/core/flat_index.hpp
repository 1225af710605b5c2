#pragma once
// FlatIndex: a hash index from keys the caller keeps to 32-bit ids, in one
// flat array of 8-byte slots (open addressing, linear probing, deletion by
// backward shift). The Trail looks up a dozen grid cells for every crumb it
// reads, most of them empty; a node-based map spends a division and a cache
// miss on each, where a probe here mostly ends at the first empty slot.
//
// The index stores no keys: each slot holds the upper 32 bits of the key's
// hash (the tag, which also gives its home slot) and the id, and the caller's
// `is_key(id)` tells a real match from a tag collision. Calls:
//
//   std::uint32_t id = index.find(hash, is_key);   // kNone when absent
//   index.insert(hash, id);                        // the key must be absent
//   index.erase(hash, is_key);                     // no-op when absent
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lost::core {

class FlatIndex {
 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

  template <class IsKey>
  std::uint32_t find(std::size_t hash, IsKey&& is_key) const {
    if (slots_.empty()) return kNone;
    const std::uint32_t tag = tag_of(hash);
    for (std::size_t i = tag & mask(); slots_[i].id != kNone; i = (i + 1) & mask())
      if (slots_[i].tag == tag && is_key(slots_[i].id)) return slots_[i].id;
    return kNone;
  }

  void insert(std::size_t hash, std::uint32_t id) {
    // At most half full: a probe for an absent key then ends within a slot or two.
    if (2 * (size_ + 1) > slots_.size()) grow();
    place(Slot{tag_of(hash), id});
    ++size_;
  }

  template <class IsKey>
  void erase(std::size_t hash, IsKey&& is_key) {
    if (slots_.empty()) return;
    const std::uint32_t tag = tag_of(hash);
    std::size_t i = tag & mask();
    for (; slots_[i].id != kNone; i = (i + 1) & mask())
      if (slots_[i].tag == tag && is_key(slots_[i].id)) break;
    if (slots_[i].id == kNone) return;
    // Backward shift: pull up each later slot of the run whose home slot does
    // not lie (cyclically) after the hole, so that no probe meets a gap.
    for (std::size_t j = (i + 1) & mask(); slots_[j].id != kNone; j = (j + 1) & mask()) {
      const std::size_t home = slots_[j].tag & mask();
      if (((j - home) & mask()) >= ((j - i) & mask())) {
        slots_[i] = slots_[j];
        i = j;
      }
    }
    slots_[i] = Slot{};
    --size_;
  }

  void clear() {
    slots_.clear();
    size_ = 0;
  }
  std::size_t size() const { return size_; }

 private:
  struct Slot {
    std::uint32_t tag = 0;
    std::uint32_t id = kNone;
  };
  // Fibonacci hashing of the caller's hash: its upper bits, well mixed.
  static std::uint32_t tag_of(std::size_t hash) {
    return static_cast<std::uint32_t>((static_cast<std::uint64_t>(hash) * 0x9E3779B97F4A7C15ULL) >> 32);
  }
  std::size_t mask() const { return slots_.size() - 1; }
  void place(Slot s) {
    std::size_t i = s.tag & mask();
    while (slots_[i].id != kNone) i = (i + 1) & mask();
    slots_[i] = s;
  }
  void grow() {
    std::vector<Slot> old(slots_.empty() ? 16 : 2 * slots_.size());
    old.swap(slots_);
    for (const Slot& s : old)
      if (s.id != kNone) place(s);
  }

  std::vector<Slot> slots_;   // a power of two long, or empty
  std::size_t size_ = 0;
};

}  // namespace lost::core
