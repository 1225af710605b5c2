// lost-agent: one robot as a process.
//   lost-agent --config FILE [--name NAME] [--domain N] [--log-level LEVEL] [--enclave-dir DIR]
// SIGINT and SIGTERM stop it cleanly (entities deleted, exit 0). Exit 2 on a
// bad command line or config (its file, key or profile named); 1 when the
// robot or the network fails.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "lost/agent/agent_config.hpp"
#include "lost/agent/agent_node.hpp"
#include "lost/common/cli.hpp"
#include "lost/common/log.hpp"
#include "lost/common/process.hpp"
#include "lost/dds/profiles.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lost-agent: one LOST robot, sharing trails over Fast DDS"};
  std::string config_file;
  lost::agent::Overrides overrides;
  app.add_option("--config", config_file, "agent config YAML")->required();
  app.add_option("--name", overrides.name, "robot name (overrides the file)");
  app.add_option("--domain", overrides.domain, "DDS domain id (overrides the file)")->check(CLI::Range(0, 232));
  app.add_option("--log-level", overrides.log_level, "trace, debug, info, warn, error");
  app.add_option("--enclave-dir", overrides.enclave_dir,
                 "DDS Security from this folder of enclave files (systemd's %d with LoadCredential=), in place of the "
                 "config's dds.security");
  if (const auto exit_code = lost::common::parse_command_line(app, argc, argv, "lost-agent")) return *exit_code;
  auto config = lost::agent::load_agent_config(config_file, overrides);
  if (!config) {
    return lost::common::usage_error("lost-agent", config.error().code.what());
  }
  const auto level = lost::common::parse_log_level(config->log_level);
  if (!level) {
    std::fprintf(stderr, "lost-agent: error: %s: field 'log.level': '%s' is not a log level\n", config_file.c_str(),
                 config->log_level.c_str());
    return 2;
  }
  lost::common::setup_logging("lost-agent/" + config->name, *level);
  spdlog::info("DDS profiles: {} ({})", config->profiles.empty() ? "none" : config->profiles.string(), config->profiles_from);
  const sigset_t stop_signals = lost::common::block_stop_signals();
  lost::common::log_terminate();
  try {
    lost::agent::AgentNode node(*config);
    lost::common::run_until_stop_signal(stop_signals, [&] { node.run(); }, [&] { node.stop(); });
  } catch (const lost::dds::ConfigError& e) {   // the user's to fix: a usage error
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
