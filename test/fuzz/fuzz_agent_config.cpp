// Fuzz target: an agent config YAML through load_agent_config(), with a
// scenario and map beside it for the inputs that name them.
#include "fuzz_files.hpp"
#include "lost/agent/agent_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto config = lost::agent::load_agent_config(lost::fuzz::write("agent.yaml", data, size));
  if (config) {
    LOST_FUZZ_ASSERT(lost::core::is_plain_name(config->name) && lost::core::is_plain_name(config->team));
    LOST_FUZZ_ASSERT(config->domain >= 0 && config->domain <= 232);
  } else {
    LOST_FUZZ_ASSERT(!config.error().code.message.empty());
  }
  return 0;
}
