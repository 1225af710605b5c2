#pragma once
// An in-memory broadcast that behaves like the DDS best-effort lost/trail
// topic: every trail sent is delivered to every other robot after a fixed
// latency, and lost with probability `loss` independently per receiver.
// Seeded, so the same seed loses the same samples.
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "lost/core/merge.hpp"

namespace lost::team {

class LossyBroadcast {
 public:
  LossyBroadcast(double latency_s, double loss, std::uint64_t seed) : latency_(latency_s), loss_(loss), rng_(seed) {}

  // Adds a receiver; returns its id.
  std::size_t join();
  void set_listening(std::size_t id, bool listening) { inboxes_.at(id).listening = listening; }

  void send(std::size_t from, core::TrailPacket packet, double now);
  // The trails due at `now` for `to`, oldest first; valid until the next deliver() for `to`.
  // Deliveries to different receivers may run at once, on different threads
  // (each touches only its inbox), but not beside a send().
  const std::vector<const core::TrailPacket*>& deliver(std::size_t to, double now);

  std::uint64_t sent() const { return sent_; }
  std::uint64_t delivered() const {
    std::uint64_t n = 0;
    for (const auto& box : inboxes_) n += box.delivered;
    return n;
  }
  std::uint64_t lost() const { return lost_; }

 private:
  struct Pending {
    double due;
    std::shared_ptr<const core::TrailPacket> packet;
  };
  struct Inbox {
    bool listening = true;
    std::deque<Pending> pending;
    std::vector<std::shared_ptr<const core::TrailPacket>> held;   // keeps the last delivery alive
    std::vector<const core::TrailPacket*> due;
    std::uint64_t delivered = 0;
  };
  double latency_;
  double loss_;
  std::mt19937_64 rng_;
  std::vector<Inbox> inboxes_;
  std::uint64_t sent_ = 0, lost_ = 0;
};

}  // namespace lost::team
