#include "tacit/arbiter/learnt_behavior_controller.hpp"

namespace tacit::arbiter {

std::unique_ptr<LearntBehaviorController> LearntBehaviorController::from_config(
    const ConfigNode& root) {
  BoundBehavior behavior = BoundBehavior::from_config(root.child("behavior"));
  return std::unique_ptr<LearntBehaviorController>(new LearntBehaviorController(
      Arbiter::single(std::move(behavior), ArbiterSettings::from_config(root), "learnt_behavior")));
}

}  // namespace tacit::arbiter
