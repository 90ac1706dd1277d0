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
  virtual Decision decide(const world_model::WorldModel& world) const = 0;
  virtual const char* name() const = 0;
};

// `controller:` names the kind (placeholder_attacker, placeholder_defender, stopped,
// learnt_behavior); throws ConfigError naming file, line and key.
std::unique_ptr<Controller> make_controller(const ConfigNode& root);

}  // namespace tacit::arbiter
