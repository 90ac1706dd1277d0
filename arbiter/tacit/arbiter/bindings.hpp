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
  // The enemy goal's open side: a point on its goal line in the middle of the wider of the
  // two gaps the opponent nearest the goal (its keeper, when within kKeeperReachM of the goal
  // centre) leaves between itself and the posts; the goal centre when no opponent is there.
  kEnemyGoalOpenSide,
};

// An opponent nearer than this to the enemy goal's centre keeps that goal (enemy_goal_open_side).
inline constexpr double kKeeperReachM = 0.5;

std::optional<ObjectBinding> parse_binding(std::string_view name);
std::string_view binding_name(ObjectBinding b);
// "ball, nearest_robot, ..." for error messages.
std::string binding_names_list();

// Where the bound object is, if the world model knows it.
std::optional<Vec2> resolve(ObjectBinding b, const world_model::WorldModel& world);

// The sideline reference angle theta_ref: 0 when the team attacks towards +x, pi otherwise.
double sideline_reference(const world_model::WorldModel& world);

}  // namespace tacit::arbiter
