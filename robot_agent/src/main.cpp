// lost-agent: one robot as a process.
//   lost-agent --config FILE [--name NAME] [--domain N] [--log-level LEVEL]
// SIGINT and SIGTERM stop it cleanly (entities deleted, exit 0).
#include <CLI/CLI.hpp>
#include <signal.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <thread>

#include "lost/agent/agent_config.hpp"
#include "lost/agent/agent_node.hpp"
#include "lost/common/log.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lost-agent: one LOST robot, sharing trails over Fast DDS"};
  std::string config_file;
  lost::agent::Overrides overrides;
  app.add_option("--config", config_file, "agent config YAML")->required();
  app.add_option("--name", overrides.name, "robot name (overrides the file)");
  app.add_option("--domain", overrides.domain, "DDS domain id (overrides the file)")->check(CLI::Range(0, 232));
  app.add_option("--log-level", overrides.log_level, "trace, debug, info, warn, error");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "lost-agent: error: %s\n", e.what());
    return 2;
  }
  auto config = lost::agent::load_agent_config(config_file, overrides);
  if (!config) {
    std::fprintf(stderr, "lost-agent: error: %s\n", config.error().code.what().c_str());
    return 2;
  }
  const auto level = lost::common::parse_log_level(config->log_level);
  if (!level) {
    std::fprintf(stderr, "lost-agent: error: %s: field 'log.level': '%s' is not a log level\n", config_file.c_str(),
                 config->log_level.c_str());
    return 2;
  }
  lost::common::setup_logging("lost-agent/" + config->name, *level);
  // An exception escaping a thread ends in std::terminate: say which before the abort.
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

  // Signals are handled here only: block them in every thread, wait for one in this.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  try {
    lost::agent::AgentNode node(*config);
    std::thread waiter([&] {
      int sig = 0;
      sigwait(&stop_signals, &sig);
      if (sig != 0) spdlog::info("signal {}: stopping", sig);
      node.stop();
    });
    node.run();
    pthread_kill(waiter.native_handle(), SIGTERM);   // release the waiter if run() ended on its own
    waiter.join();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
