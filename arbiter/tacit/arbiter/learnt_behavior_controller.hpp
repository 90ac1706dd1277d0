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

#include <map>
#include <string>

#include "tacit/arbiter/avoid_collision.hpp"
#include "tacit/arbiter/bindings.hpp"
#include "tacit/arbiter/controller.hpp"
#include "tacit/cbr/learnt_behavior.hpp"

namespace tacit::arbiter {

// A learnt behaviour with its objects bound.
class BoundBehavior {
 public:
  // `node` is the behaviour's map (name, casebase, bind).
  static BoundBehavior from_config(const ConfigNode& node);
  // The behaviour's output for this world; `known` is false when a bound object is unknown.
  Decision decide(const world_model::WorldModel& world, bool& known) const;
  const cbr::LearntBehavior& learnt() const { return learnt_; }
  const std::string& label() const { return label_; }

 private:
  BoundBehavior(cbr::LearntBehavior learnt, std::map<std::string, ObjectBinding> bindings);
  cbr::LearntBehavior learnt_;
  std::map<std::string, ObjectBinding> bindings_;
  std::string label_;          // "get_object(ball)"
  std::string bound_object_;   // for the status
};

class LearntBehaviorController final : public Controller {
 public:
  static std::unique_ptr<LearntBehaviorController> from_config(const ConfigNode& root);
  Decision decide(const world_model::WorldModel& world) const override;
  const char* name() const override { return "learnt_behavior"; }

 private:
  LearntBehaviorController(BoundBehavior behavior, AvoidCollisionParams avoid)
      : behavior_(std::move(behavior)), avoid_(avoid) {}
  BoundBehavior behavior_;
  AvoidCollisionParams avoid_;
};

}  // namespace tacit::arbiter
