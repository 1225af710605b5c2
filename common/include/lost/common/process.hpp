#pragma once
// What every LOST process's main does around its role: signals are handled
// in main only, and an escaping exception is logged before the abort.
//
//   auto signals = common::block_stop_signals();   // first: threads started later inherit the mask
//   common::log_terminate();
//   Node node(config);                             // may start DDS threads
//   common::run_until_stop_signal(signals, [&] { node.run(); }, [&] { node.stop(); });
#include <signal.h>

#include <functional>

namespace lost::common {

// Blocks SIGINT and SIGTERM in the calling thread (and so in every thread it starts).
sigset_t block_stop_signals();

// std::terminate logs the exception that caused it through spdlog, then aborts.
void log_terminate();

// Runs `run` on this thread while another waits for SIGINT or SIGTERM and
// then calls `stop`. Returns when `run` returns.
void run_until_stop_signal(const sigset_t& signals, const std::function<void()>& run, const std::function<void()>& stop);

}  // namespace lost::common
