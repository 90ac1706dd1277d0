#include "tacit/arbiter/placeholder_controller.hpp"

#include <algorithm>
#include <cmath>

namespace tacit::arbiter {

namespace {
double clamp1(double v) { return std::clamp(v, -1.0, 1.0); }
}  // namespace

PlaceholderParams PlaceholderParams::from_config(const ConfigNode& root) {
  PlaceholderParams p;
  const auto controller = root.get<std::string>("controller");
  if (controller == "placeholder_attacker") {
    p.role = PlaceholderRole::kAttacker;
  } else if (controller == "placeholder_defender") {
    p.role = PlaceholderRole::kDefender;
  } else if (controller == "stopped") {
    p.role = PlaceholderRole::kStopped;
  } else {
    root.fail("controller",
              "unknown controller '" + controller +
                  "' (expected learnt_behavior, placeholder_attacker, placeholder_defender or stopped)");
  }
  if (auto n = root.maybe_child("placeholder")) {
    n->expect_only({"turn_gain", "aligned_rad", "kick_distance_m", "kick_aligned_rad",
                    "support_offset_m", "guard_fraction"});
    p.turn_gain = n->number_or("turn_gain", p.turn_gain, 0.0, 20.0);
    p.aligned_rad = n->number_or("aligned_rad", p.aligned_rad, 0.0, 3.2);
    p.kick_distance_m = n->number_or("kick_distance_m", p.kick_distance_m, 0.0, 3.0);
    p.kick_aligned_rad = n->number_or("kick_aligned_rad", p.kick_aligned_rad, 0.0, 3.2);
    p.support_offset_m = n->number_or("support_offset_m", p.support_offset_m, 0.0, 1.5);
    p.guard_fraction = n->number_or("guard_fraction", p.guard_fraction, 0.0, 1.0);
  }
  return p;
}

const char* PlaceholderController::name() const {
  switch (params_.role) {
    case PlaceholderRole::kAttacker:
      return "placeholder_attacker";
    case PlaceholderRole::kDefender:
      return "placeholder_defender";
    case PlaceholderRole::kStopped:
      return "stopped";
  }
  return "?";
}

Decision PlaceholderController::drive_to(const world_model::WorldModel& world, Vec2 target,
                                         double face_rad) const {
  Decision d;
  const Pose2& me = world.self_pose();
  const Vec2 local = me.to_local(target);
  const double dist = local.norm();
  const double heading_error = wrap_angle(face_rad - me.theta);
  d.turn = clamp1(params_.turn_gain * heading_error);
  if (dist > 0.03) {
    // Omnidirectional: walk towards the target in the body frame, slower when far off.
    const double scale = std::min(1.0, dist / 0.15);
    d.forward = clamp1(scale * local.x / dist);
    d.strafe = clamp1(scale * local.y / dist);
  }
  return d;
}

Decision PlaceholderController::decide(const world_model::WorldModel& world) const {
  Decision d;
  if (params_.role == PlaceholderRole::kStopped) {
    d.explain({"stopped", "", 1.0, -1, 0.0});
    return d;
  }
  const Pose2& me = world.self_pose();
  const auto& ball = world.ball();
  const FieldModel& field = world.field();

  if (params_.role == PlaceholderRole::kDefender) {
    const Vec2 goal = field.own_goal(world.team());
    const Vec2 ball_at = ball ? ball->position : Vec2{0.0, 0.0};
    const Vec2 guard = goal + params_.guard_fraction * (ball_at - goal);
    d = drive_to(world, guard, (ball_at - me.position()).angle());
    d.explain({"placeholder_guard_goal", "own_goal", 1.0, -1, 0.0});
    return d;
  }

  if (world.holding_ball()) {
    const Vec2 goal = world.field().enemy_goal(world.team());
    const Polar to_goal = polar_from(me, goal);
    d.turn = clamp1(params_.turn_gain * to_goal.bearing);
    d.forward = std::abs(to_goal.bearing) < params_.aligned_rad ? 1.0 : 0.2;
    if (to_goal.range < params_.kick_distance_m &&
        std::abs(to_goal.bearing) < params_.kick_aligned_rad) {
      d.action = Action::kKick;
    }
    d.explain({"placeholder_score", "enemy_goal", 1.0, -1, to_goal.range});
    return d;
  }

  if (!ball) {
    d.turn = 0.6;  // look around
    d.explain({"placeholder_search", "ball", 1.0, -1, 0.0});
    return d;
  }

  if (world.teammate_has_ball() || !world.closest_to_ball()) {
    // Support: keep level with the ball on the other half of the field, facing the goal.
    const Vec2 goal = field.enemy_goal(world.team());
    const double side = ball->position.y > 0 ? -1.0 : 1.0;
    const double ahead = (goal.x > 0 ? 1.0 : -1.0) * 0.25;
    Vec2 spot{std::clamp(ball->position.x + ahead, -0.8, 0.8), side * params_.support_offset_m};
    d = drive_to(world, spot, (goal - me.position()).angle());
    d.explain({"placeholder_support", "nearest_teammate", 1.0, -1, 0.0});
    return d;
  }

  const Polar to_ball = polar_from(me, ball->position);
  d.turn = clamp1(params_.turn_gain * to_ball.bearing);
  d.forward = std::abs(to_ball.bearing) < params_.aligned_rad ? 1.0 : 0.15;
  if (to_ball.range < 0.4) d.forward *= 0.6;  // slow in, so the mouth can take it
  d.explain({"placeholder_get_ball", "ball", 1.0, -1, to_ball.range});
  return d;
}

}  // namespace tacit::arbiter
