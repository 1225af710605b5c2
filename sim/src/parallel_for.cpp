#include "lost/team/parallel_for.hpp"

#include <algorithm>
#include <chrono>

namespace lost::team {

ParallelFor::ParallelFor(std::size_t threads) {
  for (std::size_t i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

ParallelFor::~ParallelFor() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void ParallelFor::take_jobs() {
  // Guided: each take is a share of what is left, so the threads work on
  // runs of neighbouring indices (whose data lie side by side, where calls
  // taken one by one would write alternate neighbours on different cores)
  // and the last takes are single calls, which end the threads together.
  const std::size_t share = 2 * threads();
  for (std::size_t first = next_.load();;) {
    if (first >= n_) return;
    const std::size_t count = std::max<std::size_t>(1, (n_ - first) / share);
    if (!next_.compare_exchange_weak(first, first + count)) continue;   // first now holds the current value
    for (std::size_t i = first; i < first + count; ++i) {
      try {
        (*job_)(i);
      } catch (...) {
        std::lock_guard lock(failure_mutex_);
        if (!failure_) failure_ = std::current_exception();
      }
    }
    first = next_.load();
  }
}

void ParallelFor::work() {
  std::uint64_t seen = 0;
  for (;;) {
    // Spin for a while (a step of a small team is shorter than a wake-up), then sleep.
    const auto spin_until = std::chrono::steady_clock::now() + std::chrono::microseconds(200);
    while (generation_.load() == seen && std::chrono::steady_clock::now() < spin_until) std::this_thread::yield();
    if (generation_.load() == seen) {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return generation_.load() != seen; });
    }
    seen = generation_.load();
    if (stopping_) return;
    take_jobs();
    running_.fetch_sub(1);
  }
}

void ParallelFor::run(std::size_t n, const std::function<void(std::size_t)>& f) {
  if (workers_.empty() || n < 2) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    job_ = &f;
    n_ = n;
    next_ = 0;
    failure_ = nullptr;
    running_ = workers_.size();
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  take_jobs();
  while (running_.load() != 0) std::this_thread::yield();
  if (failure_) std::rethrow_exception(failure_);
}

}  // namespace lost::team
