#pragma once
// One learnt CBR behaviour driving the robot alone (what each behaviour is trained and
// tested as), with the analytical avoid collision on top. Configured as:
//
//   controller: learnt_behavior
//   behavior:
//     name: get_object                    # Table I behaviour
//     casebase: casebases/get_object.csv  # relative to deploy/
//     bind: {object: ball}                # object (get/avoid/parallel) or object1/object2 (defend)
//   avoid_collision: {enabled: true}
//
// It runs exactly as an arbiter whose only layer is a parallel set with this behaviour as
// its one, always active, member.

#include <memory>

#include "tacit/arbiter/arbiter.hpp"
#include "tacit/arbiter/bound_behavior.hpp"
#include "tacit/arbiter/controller.hpp"

namespace tacit::arbiter {

class LearntBehaviorController final : public Controller {
 public:
  static std::unique_ptr<LearntBehaviorController> from_config(const ConfigNode& root);
  Decision decide(const world_model::WorldModel& world) const override {
    return arbiter_->decide(world);
  }
  void reset() override { arbiter_->reset(); }
  const char* name() const override { return "learnt_behavior"; }

 private:
  explicit LearntBehaviorController(std::unique_ptr<Arbiter> arbiter)
      : arbiter_(std::move(arbiter)) {}
  std::unique_ptr<Arbiter> arbiter_;
};

}  // namespace tacit::arbiter
