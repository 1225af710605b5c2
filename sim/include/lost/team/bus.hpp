#pragma once
// An in-memory broadcast that behaves like the DDS best-effort lost/trail
// topic: every trail sent is delivered to every other robot after a fixed
// latency, and lost with probability `loss` independently per receiver.
// Seeded, so the same seed loses the same samples.
#include <deque>
#include <random>
#include <vector>

#include "lost/core/merge.hpp"

namespace lost::team {

class LossyBroadcast {
 public:
  LossyBroadcast(double latency_s, double loss, std::uint64_t seed) : latency_(latency_s), loss_(loss), rng_(seed) {}

  // Adds a receiver; returns its id. It hears what is sent from now on.
  std::size_t join();
  // A receiver that does not listen hears nothing sent meanwhile, and from
  // when it listens, only what is sent after.
  void set_listening(std::size_t id, bool listening);

  void send(std::size_t from, core::TrailPacket packet, double now);
  // The trails due at `now` for `to`, oldest first; valid until the next
  // deliver() for `to` or the next send(). Deliveries to different receivers
  // may run at once, on different threads (each touches only its inbox), but
  // not beside a send().
  const std::vector<const core::TrailPacket*>& deliver(std::size_t to, double now);

  std::uint64_t sent() const { return sent_; }
  std::uint64_t delivered() const {
    std::uint64_t n = 0;
    for (const auto& box : inboxes_) n += box.delivered;
    return n;
  }
  std::uint64_t lost() const { return lost_; }

 private:
  // One queue for all: a packet is kept once, with the receivers that lose
  // it, not copied into every inbox (a team of 1000 sends 25 trails a step).
  struct Sent {
    double due;
    std::size_t from;
    std::vector<std::uint32_t> lost_by;   // ascending
    core::TrailPacket packet;
  };
  struct Inbox {
    bool listening = true;
    std::uint64_t next = 0;             // the number of the first sent packet it has not looked at
    std::vector<const core::TrailPacket*> due;
    std::uint64_t delivered = 0;
  };
  const Sent& sent_at(std::uint64_t number) const { return queue_[number - queue_front_]; }
  void forget_delivered();

  double latency_;
  double loss_;
  std::mt19937_64 rng_;
  std::vector<Inbox> inboxes_;
  std::deque<Sent> queue_;             // in send order, which is due order (one latency for all)
  std::uint64_t queue_front_ = 0;      // the number of queue_.front()
  std::uint64_t sent_ = 0, lost_ = 0;
};

}  // namespace lost::team
