#pragma once
// The arbiter: the analytical upper layer of sec. III-E. Statically configured at start-up,
// it checks trigger conditions every control period, runs the learnt behaviours they
// select (each bound to its objects), and sends the weighted average of their outputs;
// avoid object (an override layer) and the analytical avoid collision take control when
// triggered. Configured from the agent YAML:
//
//   controller: arbiter
//   behaviors:             # the learnt behaviours this robot uses, under names of your own
//     avoid:               # name: Table I behaviour; casebase: relative to deploy/ or absolute
//       {name: avoid_object, casebase: casebases/avoid_object.csv, bind: {object: nearest_robot}}
//     get_ball: {name: get_object, casebase: casebases/get_object.csv, bind: {object: ball}}
//     get_goal: {name: get_object, casebase: casebases/get_object.csv, bind: {object: enemy_goal}}
//     sideline: {name: go_sideline, casebase: casebases/go_sideline.csv}
//   layers:                     # all evaluated every period
//     - parallel:               # every member whose `when` holds is active (default: always)
//         - {behavior: get_ball, when: "not has_ball and closest_to_ball", weight: 1}
//         - {behavior: sideline, when: "has_ball and not goal_within(1.0)"}
//     - sequence:               # one step at a time; a step ends when its `until` holds
//         - {behavior: get_ball, until: has_ball}
//         - {behavior: get_goal, until: "goal_within(0.3)", back_when: "not has_ball"}
//     - override: {behavior: avoid, when: "obstacle_ahead(0.5)", wall_margin_m: 0.3}
//   avoid_collision: {enabled: true}   # optional; see AvoidCollisionParams
//   contest_ball_m: 0.3         # optional (0: off); the ball contest, see ball_contest.hpp
//
// Each period:
//  1. Override layers update: an idle override triggers when its `when` holds and, once
//     triggered, keeps control until its `until` holds (default: until `when` no longer
//     does). Sequences skip every step whose `until` holds (a step without `until` never
//     ends; only the last may omit it); after the last step a sequence contributes nothing
//     until reset(). A step with `back_when` (not the first) hands back to the step before
//     it when that condition holds (e.g. the ball was lost on the way to the goal); the
//     step before then runs for at least that period.
//  2. If an override is triggered, the first such layer (in listed order) drives alone.
//     With `wall_margin_m` (optional, default 0: off), once a triggered override steps
//     towards a wall its centre is nearer than that, its steps towards that wall are taken
//     the other way (the field-frame component of the translation towards the wall is
//     reversed) until it releases. Avoid object sees the obstacle only (Table I), not the
//     wall, and steps away from the obstacle's side even where the wall leaves no room to
//     pass; the upper layer, which knows the field, sends it round the open side.
//     Otherwise the command is the weighted average, axis by axis, of the active parallel
//     members and of each sequence's current step (`weight`, default 1); the action (kick,
//     pass) is that of the heaviest active member proposing one (ties: the first listed).
//     A member whose bound object is unknown is listed with weight 0 and left out, except
//     get object, which turns on the spot to look for its object. Nothing active: stand.
//  3. Avoid collision (analytical) overrides whatever came out of 1-2.
// The decision lists every active behaviour with its share of the command (weights
// normalised to sum 1), case id and case distance.
//
// Conditions are those of conditions.hpp; obstacle_ahead's moving direction is that of the
// command this arbiter sent in the previous period. decide() neither allocates nor throws.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tacit/arbiter/avoid_collision.hpp"
#include "tacit/arbiter/ball_contest.hpp"
#include "tacit/arbiter/bound_behavior.hpp"
#include "tacit/arbiter/conditions.hpp"
#include "tacit/arbiter/controller.hpp"

namespace tacit::arbiter {

// The arbiter's settings besides its behaviours and layers, each read once from the top
// level of the agent configuration and used by every part of the arbiter that needs it.
struct ArbiterSettings {
  AvoidCollisionParams avoid;  // avoid_collision: (optional)
  BallContest contest;         // contest_ball_m: (optional, metres; 0 off) avoid collision's
                               // and contesting_ball's ball contest
  // Throws ConfigError naming file, line and key.
  static ArbiterSettings from_config(const ConfigNode& root);
};

class Arbiter final : public Controller {
 public:
  // Reads `behaviors`, `layers`, `avoid_collision` and `contest_ball_m` of the agent
  // configuration; throws ConfigError naming file, line and key.
  static std::unique_ptr<Arbiter> from_config(const ConfigNode& root);
  // One behaviour driving alone: a parallel set whose one member is always active. `name`
  // (what name() returns) must outlive the arbiter: pass a string literal.
  static std::unique_ptr<Arbiter> single(BoundBehavior behavior, const ArbiterSettings& settings,
                                         const char* name);

  // The bound_object views of the result point into this arbiter.
  Decision decide(const world_model::WorldModel& world) const noexcept override;
  // A new episode: sequences restart, overrides release, the robot counts as not moving.
  void reset() override;
  const char* name() const override { return name_; }

  // For status displays and tests.
  std::size_t layer_count() const { return layers_.size(); }
  // The step a sequence layer is on (its step count once it has finished).
  std::size_t sequence_step(std::size_t layer) const { return state_.at(layer).step; }
  bool override_triggered(std::size_t layer) const { return state_.at(layer).triggered; }

 private:
  enum class LayerKind { kParallel, kSequence, kOverride };
  struct Entry {
    std::size_t behavior = 0;            // index into behaviors_
    Condition when;                      // parallel: active; override: trigger; sequence: unused
    std::optional<Condition> until;      // sequence: step done; override: release
    std::optional<Condition> back_when;  // sequence: back to the step before
    double weight = 1;                   // parallel and sequence
    double wall_margin_m = 0;            // override: take a walled step the other way
  };
  struct Layer {
    LayerKind kind = LayerKind::kParallel;
    std::vector<Entry> entries;  // members, steps, or the one override
  };
  struct LayerState {
    std::size_t step = 0;    // sequence
    bool triggered = false;  // override
    // override with wall_margin_m: the walls it has stepped towards within the margin since
    // it triggered, whose way its steps are reversed (bit 0: +x, 1: -x, 2: +y, 3: -y)
    unsigned mirrored_walls = 0;
  };

  Arbiter(const char* name, const ArbiterSettings& settings) : name_(name), settings_(settings) {}
  void update_state(const ConditionContext& context) const noexcept;
  Decision blend(const world_model::WorldModel& world,
                 const ConditionContext& context) const noexcept;

  const char* name_;
  ArbiterSettings settings_;
  std::vector<BoundBehavior> behaviors_;  // fixed after construction: decisions point into it
  std::vector<Layer> layers_;

  // Run-time state carried from one period to the next. decide() stays const so callers
  // holding a const Controller keep working; one arbiter drives one robot, from one thread.
  mutable std::vector<LayerState> state_;  // one per layer
  mutable double previous_forward_ = 0;
  mutable double previous_strafe_ = 0;
  mutable AvoidCollisionState avoid_state_;
};

}  // namespace tacit::arbiter
