#pragma once
// lost-agent's one role: a robot on the team. It owns the Driver, the core
// Agent (the same code lost-sim runs) and the team participant.
//
//   AgentNode node(config);   // throws std::runtime_error with a message on failure
//   node.run();               // blocks: the control loop, 10 Hz of the body's clock
//   node.stop();              // from another thread (main's signal wait): run() returns
//
// Threads: run() is the control thread and the only one that touches the
// Agent and the Driver. A reader thread waits on the DDS WaitSet, takes
// samples, drops the robot's own echo, throttles each sender to
// max_trails_per_s of robot time, takes task Events only from the config's
// operators, and hands trails and Events over through bounded queues (the
// oldest go first when full, counted). The control loop never waits on the
// network. Rejections reach the log as a digest every 10 s of wall time
// (common/rejection_digest.hpp), never a line per sample.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "lost/agent/agent_config.hpp"
#include "lost/agent/trip_counter.hpp"
#include "lost/common/rejection_digest.hpp"
#include "lost/dds/team_participant.hpp"
#include "lost/core/agent.hpp"
#include "lost/drivers/driver.hpp"
#include "lost/sim/scenario.hpp"

namespace lost::agent {

// A bounded FIFO between threads: the oldest item goes when it is full.
template <class T>
class BoundedQueue {
 public:
  explicit BoundedQueue(std::size_t capacity) : capacity_(capacity) {}
  void push(T item) {
    std::lock_guard lock(mutex_);
    if (items_.size() == capacity_) {
      items_.pop_front();
      ++dropped_;
    }
    items_.push_back(std::move(item));
  }
  std::vector<T> drain() {
    std::lock_guard lock(mutex_);
    std::vector<T> out(std::make_move_iterator(items_.begin()), std::make_move_iterator(items_.end()));
    items_.clear();
    return out;
  }
  std::uint64_t dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  mutable std::mutex mutex_;
  std::deque<T> items_;
  std::size_t capacity_;
  std::uint64_t dropped_ = 0;
};

// A token bucket per sender, in robot time: `rate` per second, bursts of `burst`.
class SenderThrottle {
 public:
  SenderThrottle(double rate, double burst, std::size_t max_senders) : rate_(rate), burst_(burst), max_senders_(max_senders) {}
  bool admit(const std::string& sender, double now);
  std::size_t senders() const { return buckets_.size(); }   // distinct senders admitted at least once

 private:
  struct Bucket {
    double tokens, last;
  };
  double rate_, burst_;
  std::size_t max_senders_;
  std::map<std::string, Bucket> buckets_;
};

class AgentNode {
 public:
  explicit AgentNode(const AgentFileConfig& config);
  ~AgentNode();

  void run();
  void stop();
  double robot_time() const;   // the body's clock (the sim driver's: scaled wall time)

 private:
  double scaled_wall_time() const;
  void read_network();
  core::RejectCounts rejected_at_edge() const;   // by the reader thread, before the Agent
  // Each second: the status and the digest, from one count of the rejections at the edge.
  void publish_status(double now, const core::RejectCounts& at_edge);
  void warn_rejections(const core::RejectCounts& at_edge);
  void show_mind();
  void wait_for_robot_time(double t);

  AgentFileConfig config_;
  std::chrono::steady_clock::time_point wall_start_;
  double clock_offset_;                      // robot time at wall_start_
  sim::Scenario scenario_;
  std::unique_ptr<drivers::Driver> driver_;
  std::unique_ptr<core::Agent> agent_;
  std::unique_ptr<dds::TeamParticipant> dds_;
  TripCounter trip_index_;
  BoundedQueue<core::TrailPacket> trails_{1024};
  BoundedQueue<std::string> events_{64};
  SenderThrottle throttle_;
  std::atomic<std::uint64_t> throttled_{0};
  std::size_t mates_heard_ = 0;              // team-mates whose trail came (the reader thread only)
  std::atomic<std::uint64_t> forged_{0};     // trails whose robot is not their writer's name
  std::atomic<std::uint64_t> not_operator_{0};   // Events from a writer not in dds.operators
  std::set<std::string> operator_tags_;      // dds::member_tag() of each of dds.operators
  common::RejectionDigest digest_{10.0};
  std::uint64_t outside_ignored_ = 0;        // operators' Events that were not the goal (run loop)
  std::atomic<bool> running_{false};
  std::mutex stop_mutex_;
  std::condition_variable stop_cv_;
  std::thread reader_;
  // For the status, in robot time (the run loop's thread only).
  double started_ = 0.0;                     // the first step's time
  std::string outside_event_;                // the last Event taken from lost/event
  double outside_event_time_ = 0.0;
  // Steps that began a whole period or more late (the host was too busy), and the
  // robot time they lost: a starved agent steers in longer, coarser steps.
  std::uint64_t late_steps_ = 0;
  double late_s_ = 0.0;
};

}  // namespace lost::agent
