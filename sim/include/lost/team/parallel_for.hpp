#pragma once
// A small fixed pool for one kind of work: run(n, f) calls f(i) for every i
// in [0, n), spread over the calling thread and threads - 1 workers, and
// returns once every call has returned. Which thread runs which i is not
// fixed, so f(i) must touch only what belongs to i; the caller then combines
// the results in index order, and the outcome is the same for any thread
// count. Each thread takes runs of neighbouring indices, a share of what is
// left, so that no two cores write neighbouring data by turns. A worker spins briefly before it sleeps: lost-sim calls run() ten
// times a simulated second, and waking a sleeping thread costs more than a
// small team's step.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace lost::team {

class ParallelFor {
 public:
  explicit ParallelFor(std::size_t threads);   // 0 or 1: no workers, run() calls f inline
  ~ParallelFor();
  ParallelFor(const ParallelFor&) = delete;
  ParallelFor& operator=(const ParallelFor&) = delete;

  // Rethrows the first exception an f(i) threw, once every call has ended.
  void run(std::size_t n, const std::function<void(std::size_t)>& f);
  std::size_t threads() const { return workers_.size() + 1; }

 private:
  void work();
  void take_jobs();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<std::size_t> running_{0};   // workers still in this generation
  std::atomic<bool> stopping_{false};
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t n_ = 0;
  std::atomic<std::size_t> next_{0};
  std::exception_ptr failure_;
  std::mutex failure_mutex_;
};

}  // namespace lost::team
