// libFuzzer target: a scenario file (deploy/scenarios/*.yaml). Any input either loads or is
// a ConfigError (one line, exit 2 in tacit-sim); anything else escaping is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "tacit/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto scenario =
        tacit::sim::Scenario::from_config(tacit::ConfigNode::from_string(text, "fuzz.yaml"));
    // What tacit-sim does next with a loaded scenario: look robots up by id.
    for (const auto& r : scenario.robots) {
      if (scenario.robot_index(r.id) < 0) __builtin_trap();
    }
  } catch (const tacit::ConfigError&) {
  }
  return 0;
}
