#include "lost/common/process.hpp"

#include <pthread.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <cstdlib>
#include <exception>
#include <thread>

namespace lost::common {

sigset_t block_stop_signals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

void log_terminate() {
  std::set_terminate([] {
    try {
      if (auto e = std::current_exception()) std::rethrow_exception(e);
      spdlog::critical("terminate without an exception");
    } catch (const std::exception& e) {
      spdlog::critical("terminate: {}", e.what());
    } catch (...) {
      spdlog::critical("terminate: unknown exception");
    }
    spdlog::shutdown();
    std::abort();
  });
}

void run_until_stop_signal(const sigset_t& signals, const std::function<void()>& run, const std::function<void()>& stop) {
  std::atomic<bool> finished{false};
  std::thread waiter([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    if (finished) return;
    spdlog::info("signal {}: stopping", sig);
    stop();
  });
  run();
  finished = true;
  pthread_kill(waiter.native_handle(), SIGTERM);   // release the waiter: run() ended on its own
  waiter.join();
}

}  // namespace lost::common
