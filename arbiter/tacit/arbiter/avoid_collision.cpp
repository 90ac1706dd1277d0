#include "tacit/arbiter/avoid_collision.hpp"

#include <algorithm>
#include <cmath>

#include "tacit/camera_model.hpp"

namespace tacit::arbiter {

AvoidCollisionParams AvoidCollisionParams::from_config(const ConfigNode& node) {
  if (node.has("contest_ball_m")) {
    node.fail("contest_ball_m",
              "moved to the top level of the agent configuration (contest_ball_m: an arbiter-level "
              "setting that avoid collision and the condition contesting_ball both use)");
  }
  node.expect_only({"enabled", "trigger_distance_m", "cone_rad", "ball_reach_m", "ball_cone_rad",
                    "pass_aligned_rad", "pass_max_behind_m", "pass_lane_m", "turn_gain",
                    "commit_to_pass", "wall_clearance_m", "wall_cone_rad", "wall_back", "wall_pass",
                    "contest_cone_rad", "blocked_pass_s"});
  AvoidCollisionParams p;
  p.enabled = node.get_or<bool>("enabled", p.enabled);
  p.trigger_distance_m = node.number_or("trigger_distance_m", p.trigger_distance_m, 0.0, 2.0);
  p.cone_rad = node.number_or("cone_rad", p.cone_rad, 0.0, kPi);
  p.ball_reach_m = node.number_or("ball_reach_m", p.ball_reach_m, 0.0, 0.5);
  p.ball_cone_rad = node.number_or("ball_cone_rad", p.cone_rad, 0.0, kPi);
  p.pass_aligned_rad = node.number_or("pass_aligned_rad", p.pass_aligned_rad, 0.0, kPi);
  p.pass_max_behind_m = node.number_or("pass_max_behind_m", p.pass_max_behind_m, 0.0, 10.0);
  p.pass_lane_m = node.number_or("pass_lane_m", p.pass_lane_m, 0.0, 1.0);
  p.turn_gain = node.number_or("turn_gain", p.turn_gain, 0.0, 20.0);
  p.commit_to_pass = node.get_or<bool>("commit_to_pass", p.commit_to_pass);
  p.wall_clearance_m = node.number_or("wall_clearance_m", p.wall_clearance_m, 0.0, 0.5);
  p.wall_cone_rad = node.number_or("wall_cone_rad", p.wall_cone_rad, 0.0, kPi / 2);
  p.wall_back = node.number_or("wall_back", p.wall_back, 0.0, 1.0);
  p.wall_pass = node.get_or<bool>("wall_pass", p.wall_pass);
  p.contest_cone_rad = node.number_or("contest_cone_rad", p.contest_cone_rad, 0.0, kPi);
  p.blocked_pass_s = node.number_or("blocked_pass_s", p.blocked_pass_s, 0.0, 60.0);
  return p;
}

namespace {

constexpr double kBallRadiusM = Appearance::ball_radius_m;
// Where a held ball is, from the holder's pose: ahead of the nose of an ERS-7 (half its body,
// the ball's radius and the weld's gap).
constexpr double kHeldBallAheadM = 0.15 + kBallRadiusM + 0.005;

// Is the held ball nearer than the clearance to a wall the holder faces into? The end walls
// stop beside the goal mouth (where the ball clears the posts, it is a goal, not a wall).
bool wall_ahead(const world_model::WorldModel& world, const AvoidCollisionParams& params) {
  if (!(params.wall_clearance_m > 0) || !world.holding_ball()) return false;
  const Pose2& me = world.self_pose();
  const Vec2 facing{std::cos(me.theta), std::sin(me.theta)};
  const Vec2 ball = me.position() + kHeldBallAheadM * facing;
  const FieldModel& f = world.field();
  const double reach = kBallRadiusM + params.wall_clearance_m;
  const double into = std::cos(params.wall_cone_rad);
  auto faces = [&](Vec2 outward) { return dot(facing, outward) > into; };
  if (f.half_width() - std::abs(ball.y) < reach && faces({0.0, std::copysign(1.0, ball.y)})) {
    return true;
  }
  const bool beside_mouth = std::abs(ball.y) > 0.5 * f.goal_width_m - kBallRadiusM;
  return beside_mouth && f.half_length() - std::abs(ball.x) < reach &&
         faces({std::copysign(1.0, ball.x), 0.0});
}

// Does the line from the robot through `ball` cross the enemy goal line inside the mouth (so
// walking into the ball and whoever holds it carries it into the goal)?
bool pushes_into_goal(const world_model::WorldModel& world, Vec2 ball) {
  const Vec2 me = world.self_pose().position();
  const Vec2 goal = world.field().enemy_goal(world.team());
  const Vec2 d = ball - me;
  if (!(d.x * (goal.x - me.x) > 0)) return false;  // walking away from the goal line
  const double t = (goal.x - me.x) / d.x;
  return std::abs(me.y + t * d.y - goal.y) < 0.5 * world.field().goal_width_m;
}

// Holding the ball and walking on (the proposal goes forward), is an opponent pressing on the
// ball: in the motion's cone (ball_cone_rad) and nearer to the held ball than the contest
// radius?
bool pressed(const world_model::WorldModel& world, const Decision& proposed,
             const AvoidCollisionParams& params, const BallContest& contest) {
  if (!world.holding_ball() || !(contest.radius_m > 0) || !(proposed.forward > 0)) return false;
  const Pose2& me = world.self_pose();
  const Vec2 ball = me.position() + kHeldBallAheadM * Vec2{std::cos(me.theta), std::sin(me.theta)};
  const double heading = std::atan2(proposed.strafe, proposed.forward);  // robot frame
  for (const auto& o : world.opponents()) {
    const double off = std::abs(wrap_angle(polar_from(me, o.position).bearing - heading));
    if (off < params.ball_cone_rad && (o.position - ball).norm() < contest.radius_m) return true;
  }
  return false;
}

}  // namespace

std::optional<Decision> avoid_collision(const world_model::WorldModel& world,
                                        const Decision& proposed,
                                        const AvoidCollisionParams& params,
                                        const BallContest& contest, AvoidCollisionState* state) {
  if (!params.enabled) return std::nullopt;
  const Pose2& me = world.self_pose();
  const world_model::Teammate* mate = world.holding_ball() ? world.nearest_teammate() : nullptr;
  if (mate) {
    const Vec2 goal = world.field().enemy_goal(world.team());
    const double ahead = std::copysign(1.0, goal.x) * (mate->pose.x - me.x);
    if (ahead < -params.pass_max_behind_m) mate = nullptr;  // no pass back: slide past instead
  }
  // Is an opponent in the way of a pass to the teammate (ahead of the holder, near the line)?
  auto lane_blocked = [&] {
    if (!(params.pass_lane_m > 0)) return false;
    const Vec2 from = me.position(), d = mate->pose.position() - from;
    const double len2 = dot(d, d);
    for (const auto& o : world.opponents()) {
      const double along = dot(o.position - from, d);
      if (along < 0) continue;  // behind the holder
      const double t = len2 > 0 ? std::min(1.0, along / len2) : 0.0;
      if ((o.position - (from + t * d)).norm() < params.pass_lane_m) return true;
    }
    return false;
  };
  const bool lane_clear = mate && !lane_blocked();
  const bool wall = wall_ahead(world, params);
  auto turn_to_pass = [&] {
    Decision d;
    if (wall) d.forward = -params.wall_back;  // the turn would press the ball into the wall
    const Polar to_mate = polar_from(me, mate->pose.position());
    d.turn = std::clamp(params.turn_gain * to_mate.bearing, -1.0, 1.0);
    const bool aligned = std::abs(to_mate.bearing) < params.pass_aligned_rad;
    const bool pass = aligned && lane_clear;
    if (pass) d.action = Action::kPass;
    if (state) state->passing = params.commit_to_pass && !pass;
    d.explain({"avoid_collision", "nearest_teammate", 1.0, -1, to_mate.range});
    return d;
  };
  // Blocked for blocked_pass_s: pass, committed, backing off the opponent pressing on the ball.
  if (state && params.blocked_pass_s > 0 && !state->passing_blocked) {
    if (!mate || !pressed(world, proposed, params, contest)) {
      state->blocked_since_s = -1.0;
    } else if (state->blocked_since_s < 0) {
      state->blocked_since_s = world.now_s();
    } else if (world.now_s() - state->blocked_since_s >= params.blocked_pass_s) {
      state->blocked_since_s = -1.0;
      state->passing_blocked = true;
    }
  }
  if (state && state->passing_blocked) {
    if (mate) {
      Decision d = turn_to_pass();
      d.forward = -params.wall_back;
      d.activations[0].bound_object = "blocked";
      state->passing = false;
      // Committed until it passes, unless an opponent stands in the pass lane (pass_lane_m):
      // then no pass can go, and backing off for ever would be a deadlock of its own; the
      // wait for blocked_pass_s starts again.
      state->passing_blocked = d.action != Action::kPass && lane_clear;
      return d;
    }
    state->passing_blocked = false;  // the ball (or the teammate) is gone
  }
  if (state && state->passing) {
    if (mate) return turn_to_pass();  // committed: finish the pass
    state->passing = false;           // the ball (or the teammate) is gone
  }
  if (wall && proposed.forward > 0) {
    if (lane_clear && params.wall_pass) return turn_to_pass();
    Decision d;  // back off the wall, turning as proposed (towards the goal, say)
    d.forward = -params.wall_back;
    d.turn = proposed.turn;
    d.explain({"avoid_collision", "wall", 1.0, -1, 0.0});
    return d;
  }
  const double speed = std::hypot(proposed.forward, proposed.strafe);
  if (speed < 0.05) return std::nullopt;  // not moving: nothing to run into
  const double heading = std::atan2(proposed.strafe, proposed.forward);  // robot frame
  bool imminent = false;
  // Holding the ball, the robot's front is the ball's: it meets an opponent in its way sooner,
  // and one closing in from the side can pin it (a teammate takes nothing).
  const bool holding = world.holding_ball();
  const double opponent_trigger = params.trigger_distance_m + (holding ? params.ball_reach_m : 0.0);
  const double opponent_cone = holding ? params.ball_cone_rad : params.cone_rad;
  double nearest_range = std::max(opponent_trigger, params.trigger_distance_m), nearest_bearing = 0;
  auto check = [&](Vec2 other, double trigger, double cone) {
    const Polar p = polar_from(me, other);
    if (p.range < trigger && std::abs(wrap_angle(p.bearing - heading)) < cone) {
      imminent = true;
      if (p.range <= nearest_range) nearest_range = p.range, nearest_bearing = p.bearing;
    }
  };
  for (const auto& t : world.teammates()) {
    check(t.pose.position(), params.trigger_distance_m, params.cone_rad);
  }
  const bool contest_possible = contest.possible(world);
  for (const auto& o : world.opponents()) {
    if (contest_possible && contest.at_ball(world, o.position)) {
      const Vec2 ball = world.ball()->position;
      const double apart =
          std::abs(wrap_angle(polar_from(me, o.position).bearing - polar_from(me, ball).bearing));
      if (apart < params.contest_cone_rad || pushes_into_goal(world, ball)) continue;
    }
    check(o.position, opponent_trigger, opponent_cone);
  }
  if (!imminent) return std::nullopt;

  if (lane_clear) return turn_to_pass();
  Decision d;
  d.turn = proposed.turn;  // stop walking; turning on the spot is safe
  // No closer: keep only the part of the motion that does not approach the robot in the
  // way, so the robot slides past it instead of standing in front of it for ever.
  const double ux = std::cos(nearest_bearing), uy = std::sin(nearest_bearing);
  const double towards = proposed.forward * ux + proposed.strafe * uy;
  // The remainder is no longer than the proposal but one axis may grow (a robot beside and a
  // little behind, the proposal full ahead and sideways): the axes stay in [-1, 1], or the
  // command is rejected on the wire and a lockstep sim waits for it for ever.
  d.forward = std::clamp(proposed.forward - std::max(0.0, towards) * ux, -1.0, 1.0);
  d.strafe = std::clamp(proposed.strafe - std::max(0.0, towards) * uy, -1.0, 1.0);
  d.explain({"avoid_collision", "nearest_robot", 1.0, -1, nearest_range});
  return d;
}

}  // namespace tacit::arbiter
