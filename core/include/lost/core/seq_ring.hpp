#pragma once
// A first-in first-out store whose elements are named by a sequence number:
// push_back() returns the number, at() finds it, pop_front() drops the oldest.
// Elements live in fixed blocks, so it never holds more than one block of
// slack and never moves what it holds (a vector that doubles would hold up to
// twice its size). Numbers are 32 bits and wrap: at most 2^32 - 1 elements
// may be live at once.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace lost::core {

template <class T, unsigned BlockShift = 8>
class SeqRing {
 public:
  std::uint32_t push_back(const T& v) {
    const std::size_t pos = head_ + size_;
    if ((pos >> BlockShift) == blocks_.size()) blocks_.push_back(take_block());
    blocks_[pos >> BlockShift][pos & kMask] = v;
    ++size_;
    return front_seq_ + static_cast<std::uint32_t>(size_ - 1);
  }
  // Requires !empty().
  void pop_front() {
    ++front_seq_;
    --size_;
    if (++head_ == kBlock) {
      spare_ = std::move(blocks_.front());   // the next block comes from here, not the heap
      blocks_.erase(blocks_.begin());
      head_ = 0;
    }
  }
  void clear() {
    blocks_.clear();
    head_ = size_ = 0;
  }
  // Requires `seq` to be live: front_seq() <= seq < front_seq() + size(), in wrapping order.
  const T& at(std::uint32_t seq) const { return slot(seq); }
  T& at(std::uint32_t seq) { return slot(seq); }
  const T& front() const { return blocks_.front()[head_]; }

  std::uint32_t front_seq() const { return front_seq_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  SeqRing() = default;
  explicit SeqRing(std::uint32_t first_seq) : front_seq_(first_seq) {}   // the first push's number
  SeqRing(const SeqRing& other) : head_(other.head_), size_(other.size_), front_seq_(other.front_seq_) {
    for (const auto& b : other.blocks_) {
      blocks_.push_back(std::make_unique<T[]>(kBlock));
      std::copy(b.get(), b.get() + kBlock, blocks_.back().get());
    }
  }
  SeqRing& operator=(const SeqRing& other) {
    if (this != &other) *this = SeqRing(other);
    return *this;
  }
  SeqRing(SeqRing&&) noexcept = default;
  SeqRing& operator=(SeqRing&&) noexcept = default;

 private:
  static constexpr std::size_t kBlock = std::size_t{1} << BlockShift;
  static constexpr std::size_t kMask = kBlock - 1;

  T& slot(std::uint32_t seq) const {
    const std::size_t pos = head_ + static_cast<std::uint32_t>(seq - front_seq_);
    return blocks_[pos >> BlockShift][pos & kMask];
  }
  std::unique_ptr<T[]> take_block() {
    if (spare_) return std::move(spare_);
    return std::make_unique<T[]>(kBlock);
  }

  std::vector<std::unique_ptr<T[]>> blocks_;
  std::unique_ptr<T[]> spare_;
  std::size_t head_ = 0;        // the front element's index in blocks_.front()
  std::size_t size_ = 0;
  std::uint32_t front_seq_ = 0;
};

}  // namespace lost::core
