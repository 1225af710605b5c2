#include "lost/team/bus.hpp"

namespace lost::team {

std::size_t LossyBroadcast::join() {
  inboxes_.emplace_back();
  return inboxes_.size() - 1;
}

void LossyBroadcast::send(std::size_t from, core::TrailPacket packet, double now) {
  ++sent_;
  auto shared = std::make_shared<const core::TrailPacket>(std::move(packet));
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  for (std::size_t to = 0; to < inboxes_.size(); ++to) {
    if (to == from || !inboxes_[to].listening) continue;
    if (loss_ > 0.0 && coin(rng_) < loss_) {
      ++lost_;
      continue;
    }
    inboxes_[to].pending.push_back(Pending{now + latency_, shared});
  }
}

const std::vector<const core::TrailPacket*>& LossyBroadcast::deliver(std::size_t to, double now) {
  Inbox& box = inboxes_.at(to);
  box.held.clear();
  box.due.clear();
  // The latency is the same for all, so the queue is in due order.
  while (!box.pending.empty() && box.pending.front().due <= now + 1e-9) {
    box.held.push_back(std::move(box.pending.front().packet));
    box.due.push_back(box.held.back().get());
    box.pending.pop_front();
    ++box.delivered;
  }
  return box.due;
}

}  // namespace lost::team
