#include "lost/team/bus.hpp"

#include <algorithm>

namespace lost::team {

std::size_t LossyBroadcast::join() {
  inboxes_.emplace_back();
  inboxes_.back().next = sent_;
  return inboxes_.size() - 1;
}

void LossyBroadcast::set_listening(std::size_t id, bool listening) {
  Inbox& box = inboxes_.at(id);
  if (listening && !box.listening) box.next = sent_;
  box.listening = listening;
}

void LossyBroadcast::send(std::size_t from, core::TrailPacket packet, double now) {
  forget_delivered();
  Sent s{now + latency_, from, {}, std::move(packet)};
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  for (std::size_t to = 0; to < inboxes_.size(); ++to) {
    if (to == from || !inboxes_[to].listening) continue;
    if (loss_ > 0.0 && coin(rng_) < loss_) {
      ++lost_;
      s.lost_by.push_back(static_cast<std::uint32_t>(to));
    }
  }
  queue_.push_back(std::move(s));
  ++sent_;
}

void LossyBroadcast::forget_delivered() {
  // What every listening receiver has looked at is gone for good: a
  // receiver that stops listening hears nothing sent before it listens again.
  std::uint64_t oldest = sent_;
  for (const Inbox& box : inboxes_)
    if (box.listening) oldest = std::min(oldest, box.next);
  while (queue_front_ < oldest) {
    queue_.pop_front();
    ++queue_front_;
  }
}

const std::vector<const core::TrailPacket*>& LossyBroadcast::deliver(std::size_t to, double now) {
  Inbox& box = inboxes_.at(to);
  box.due.clear();
  if (!box.listening) return box.due;
  for (; box.next < sent_; ++box.next) {
    const Sent& s = sent_at(box.next);
    if (s.due > now + 1e-9) break;
    if (s.from == to || std::binary_search(s.lost_by.begin(), s.lost_by.end(), static_cast<std::uint32_t>(to))) continue;
    box.due.push_back(&s.packet);
    ++box.delivered;
  }
  return box.due;
}

}  // namespace lost::team
