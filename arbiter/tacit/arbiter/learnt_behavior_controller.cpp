#include "tacit/arbiter/learnt_behavior_controller.hpp"

namespace tacit::arbiter {

std::unique_ptr<LearntBehaviorController> LearntBehaviorController::from_config(
    const ConfigNode& root) {
  BoundBehavior behavior = BoundBehavior::from_config(root.child("behavior"));
  AvoidCollisionParams avoid;
  if (auto n = root.maybe_child("avoid_collision")) avoid = AvoidCollisionParams::from_config(*n);
  return std::unique_ptr<LearntBehaviorController>(
      new LearntBehaviorController(Arbiter::single(std::move(behavior), avoid, "learnt_behavior")));
}

}  // namespace tacit::arbiter
