// libFuzzer target: an arbiter trigger condition ("not has_ball and goal_within(1.0)").
// Any text either parses (and then evaluates without trouble) or is a ConditionError.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tacit/arbiter/conditions.hpp"
#include "tacit/world_model/world_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const tacit::world_model::WorldModel world("r1", tacit::Team::kBlue,
                                                    tacit::FieldModel::standard(), {});
  try {
    const auto c = tacit::arbiter::Condition::parse(
        std::string_view(reinterpret_cast<const char*>(data), size));
    (void)c.evaluate({.world = world, .moving_direction_rad = 0.3});
  } catch (const tacit::arbiter::ConditionError&) {
  }
  return 0;
}
