#pragma once
// What drives a robot each control period: the upper layer's interface. The agent holds one
// controller, made from its YAML configuration at start-up.

#include <memory>

#include "tacit/arbiter/decision.hpp"
#include "tacit/config.hpp"
#include "tacit/world_model/world_model.hpp"

namespace tacit::arbiter {

class Controller {
 public:
  virtual ~Controller() = default;
  // Called once per control period, in order. A controller may carry state from one call
  // to the next (an arbiter's sequences and overrides), so one controller drives one robot.
  virtual Decision decide(const world_model::WorldModel& world) const = 0;
  // A new episode starts (robots placed anew): forget what carried over from the last one,
  // e.g. how far a sequence had got. The agent calls it from AgentCore::start_episode.
  virtual void reset() {}
  virtual const char* name() const = 0;
};

// `controller:` names the kind (arbiter, learnt_behavior, placeholder_attacker,
// placeholder_defender, stopped); throws ConfigError naming file, line and key.
std::unique_ptr<Controller> make_controller(const ConfigNode& root);

}  // namespace tacit::arbiter
