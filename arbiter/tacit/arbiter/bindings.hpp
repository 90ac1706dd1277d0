#pragma once
// Object bindings (sec. III-E): which object of the world model a behaviour's input is.

#include <optional>
#include <string>
#include <string_view>

#include "tacit/geometry.hpp"
#include "tacit/world_model/world_model.hpp"

namespace tacit::arbiter {

enum class ObjectBinding {
  kBall,
  kNearestRobot,
  kNearestTeammate,
  kNearestOpponent,
  kOwnGoal,
  kEnemyGoal,
};

std::optional<ObjectBinding> parse_binding(std::string_view name);
std::string_view binding_name(ObjectBinding b);
// "ball, nearest_robot, ..." for error messages.
std::string binding_names_list();

// Where the bound object is, if the world model knows it.
std::optional<Vec2> resolve(ObjectBinding b, const world_model::WorldModel& world);

// The sideline reference angle theta_ref: 0 when the team attacks towards +x, pi otherwise.
double sideline_reference(const world_model::WorldModel& world);

}  // namespace tacit::arbiter
