#include "tacit/arbiter/bindings.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace tacit::arbiter {

namespace {
constexpr std::array<std::pair<ObjectBinding, std::string_view>, 7> kNames{{
    {ObjectBinding::kBall, "ball"},
    {ObjectBinding::kNearestRobot, "nearest_robot"},
    {ObjectBinding::kNearestTeammate, "nearest_teammate"},
    {ObjectBinding::kNearestOpponent, "nearest_opponent"},
    {ObjectBinding::kOwnGoal, "own_goal"},
    {ObjectBinding::kEnemyGoal, "enemy_goal"},
    {ObjectBinding::kEnemyGoalOpenSide, "enemy_goal_open_side"},
}};

// The middle of the wider gap between the keeper's centre and a post, on the goal line.
Vec2 open_side(const world_model::WorldModel& world) {
  const Vec2 goal = world.field().enemy_goal(world.team());
  const world_model::Opponent* keeper = world.nearest_opponent_to(goal);
  if (!keeper || !((keeper->position - goal).norm() < kKeeperReachM)) return goal;
  const double post = 0.5 * world.field().goal_width_m;
  const double y = std::clamp(keeper->position.y - goal.y, -post, post);
  const double far_post = y >= 0 ? -post : post;  // exactly central: the -y side
  return {goal.x, goal.y + 0.5 * (y + far_post)};
}
}  // namespace

std::optional<ObjectBinding> parse_binding(std::string_view name) {
  for (const auto& [b, n] : kNames) {
    if (n == name) return b;
  }
  return std::nullopt;
}

std::string_view binding_name(ObjectBinding b) {
  for (const auto& [k, n] : kNames) {
    if (k == b) return n;
  }
  return "?";
}

std::string binding_names_list() {
  std::string out;
  for (const auto& [b, n] : kNames) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

std::optional<Vec2> resolve(ObjectBinding b, const world_model::WorldModel& world) {
  switch (b) {
    case ObjectBinding::kBall:
      if (world.ball()) return world.ball()->position;
      return std::nullopt;
    case ObjectBinding::kNearestTeammate:
      if (const auto* t = world.nearest_teammate()) return t->pose.position();
      return std::nullopt;
    case ObjectBinding::kNearestOpponent:
      return world.nearest_opponent();
    case ObjectBinding::kNearestRobot: {
      const auto mate = resolve(ObjectBinding::kNearestTeammate, world);
      const auto opp = resolve(ObjectBinding::kNearestOpponent, world);
      if (!mate) return opp;
      if (!opp) return mate;
      const Vec2 me = world.self_pose().position();
      return (*mate - me).norm() <= (*opp - me).norm() ? mate : opp;
    }
    case ObjectBinding::kOwnGoal:
      return world.field().own_goal(world.team());
    case ObjectBinding::kEnemyGoal:
      return world.field().enemy_goal(world.team());
    case ObjectBinding::kEnemyGoalOpenSide:
      return open_side(world);
  }
  return std::nullopt;
}

double sideline_reference(const world_model::WorldModel& world) {
  return world.field().enemy_goal(world.team()).x > 0 ? 0.0 : kPi;
}

}  // namespace tacit::arbiter
