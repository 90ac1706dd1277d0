#include "tacit/arbiter/controller.hpp"

#include "tacit/arbiter/arbiter.hpp"
#include "tacit/arbiter/learnt_behavior_controller.hpp"
#include "tacit/arbiter/placeholder_controller.hpp"

namespace tacit::arbiter {

std::unique_ptr<Controller> make_controller(const ConfigNode& root) {
  const auto kind = root.get<std::string>("controller");
  if (kind == "arbiter") return Arbiter::from_config(root);
  if (kind == "learnt_behavior") return LearntBehaviorController::from_config(root);
  if (kind == "placeholder_attacker" || kind == "placeholder_defender" || kind == "stopped") {
    return std::make_unique<PlaceholderController>(PlaceholderParams::from_config(root));
  }
  root.fail("controller", "unknown controller '" + kind +
                              "' (expected arbiter, learnt_behavior, placeholder_attacker, "
                              "placeholder_defender or stopped)");
}

}  // namespace tacit::arbiter
