// libFuzzer target: an agent configuration (deploy/agents/*.yaml): controller, arbiter
// behaviours, layers and conditions, localisation and world-model parameters. Case-bases
// named in the input are read from deploy/ as the agent would. Any input either loads or is
// a ConfigError; anything else escaping is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "tacit/agent/agent_core.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto config =
        tacit::agent::AgentConfig::from_config(tacit::ConfigNode::from_string(text, "fuzz.yaml"));
    // A loaded configuration must make a working robot: one control period on no data.
    tacit::agent::AgentCore core("r1", tacit::Team::kBlue, tacit::FieldModel::standard(), config);
    core.start_episode(1);
    (void)core.step(tacit::agent::Perception{});
  } catch (const tacit::ConfigError&) {
  }
  return 0;
}
