#pragma once
// PLACEHOLDER: a small analytical get-the-ball-and-score controller (and a goal-keeping
// defender) that closes the loop before the learnt CBR behaviours exist. The learning and
// arbiter issues replace it; configs name it "placeholder_*" so nobody mistakes it for
// the paper's system.

#include <string>

#include "tacit/arbiter/controller.hpp"
#include "tacit/arbiter/decision.hpp"
#include "tacit/config.hpp"
#include "tacit/world_model/world_model.hpp"

namespace tacit::arbiter {

enum class PlaceholderRole { kAttacker, kDefender, kStopped };

struct PlaceholderParams {
  PlaceholderRole role = PlaceholderRole::kAttacker;
  double turn_gain = 1.5;           // turn command per radian of bearing error
  double aligned_rad = 0.35;        // walk at full speed when the target is this close ahead
  double kick_distance_m = 0.55;    // kick when the goal is nearer than this...
  double kick_aligned_rad = 0.12;   // ...and this well aligned
  double support_offset_m = 0.45;   // lateral offset a supporting attacker keeps
  double guard_fraction = 0.25;     // defender stands this far from its goal towards the ball

  // `controller: placeholder_attacker | placeholder_defender | stopped` plus optional
  // `placeholder:` tunables.
  static PlaceholderParams from_config(const ConfigNode& root);
};

class PlaceholderController final : public Controller {
 public:
  explicit PlaceholderController(const PlaceholderParams& params) : params_(params) {}
  Decision decide(const world_model::WorldModel& world) const override;
  const char* name() const override;

 private:
  Decision drive_to(const world_model::WorldModel& world, Vec2 target, double face_rad) const;
  PlaceholderParams params_;
};

}  // namespace tacit::arbiter
