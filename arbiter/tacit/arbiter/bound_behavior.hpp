#pragma once
// A learnt CBR behaviour with its objects bound to the world model (sec. III-E: "this upper
// layer also determines which input is sent to each low level behavior"). Configured as a
// map:
//
//   name: get_object                    # Table I behaviour
//   casebase: casebases/get_object.csv  # relative to deploy/, or absolute
//   bind: {object: ball}                # object (get/avoid/parallel), object1 + object2
//                                       # (defend), nothing (go_sideline)

#include <optional>
#include <string>
#include <string_view>

#include "tacit/arbiter/bindings.hpp"
#include "tacit/arbiter/decision.hpp"
#include "tacit/cbr/learnt_behavior.hpp"
#include "tacit/config.hpp"
#include "tacit/world_model/world_model.hpp"

namespace tacit::arbiter {

// What one behaviour proposes for this period.
struct BehaviorOutput {
  // The command, explained by one activation (weight 1) whose bound_object points into the
  // BoundBehavior: keep the behaviour alive while the decision is used.
  Decision decision;
  // False when a bound object is unknown and the behaviour has nothing to propose (get object
  // still contributes: it turns on the spot to look for its object).
  bool contributes = true;
};

class BoundBehavior {
 public:
  // `node` is the behaviour's map (name, casebase, bind); throws ConfigError naming file,
  // line and key.
  static BoundBehavior from_config(const ConfigNode& node);
  // `object1` / `object2` fill the Situation slots Table I uses for `learnt`'s behaviour
  // (see cbr::Situation); the others are ignored. Throws std::invalid_argument when a slot
  // the behaviour needs is empty.
  BoundBehavior(cbr::LearntBehavior learnt, std::optional<ObjectBinding> object1,
                std::optional<ObjectBinding> object2);

  BehaviorOutput decide(const world_model::WorldModel& world) const noexcept;

  cbr::Behavior behavior() const { return learnt_.behavior(); }
  const cbr::LearntBehavior& learnt() const { return learnt_; }
  const std::string& label() const { return label_; }                // "get_object(ball)"
  const std::string& bound_object() const { return bound_object_; }  // "ball", "sideline"

  // Turn command get object and defend object use to look for an object they do not know
  // about.
  static constexpr double kSearchTurn = 0.6;
  // Defend object without an attacker: turned away from the defended object to this much.
  static constexpr double kFacingAway_rad = 0.5;

 private:
  cbr::LearntBehavior learnt_;
  std::optional<ObjectBinding> object1_;
  std::optional<ObjectBinding> object2_;
  std::string label_;
  std::string bound_object_;
};

}  // namespace tacit::arbiter
