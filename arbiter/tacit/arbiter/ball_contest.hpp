#pragma once
// The ball contest, an arbiter-level setting (`contest_ball_m` at the top of the agent YAML,
// read once by ArbiterSettings): a robot without the ball and closest to it, while no
// teammate holds it, contests a ball that an opponent holds or is about to take (the opponent
// is nearer than radius_m to the believed ball). Contesting, it walks on into the ball: avoid
// collision does not stop for that opponent, and the condition `contesting_ball` holds (test
// 2's attackers keep avoid object off with it). 0 (the default): the robot never contests.

#include "tacit/geometry.hpp"
#include "tacit/world_model/world_model.hpp"

namespace tacit::arbiter {

struct BallContest {
  double radius_m = 0.0;

  // Could this robot contest the ball (everything but an opponent at it)?
  bool possible(const world_model::WorldModel& world) const {
    return radius_m > 0 && !world.holding_ball() && world.ball() && !world.teammate_has_ball() &&
           world.closest_to_ball();
  }
  // Is an opponent at `opponent` at the ball (the one to take it from)? Only meaningful when
  // possible().
  bool at_ball(const world_model::WorldModel& world, Vec2 opponent) const {
    return (opponent - world.ball()->position).norm() < radius_m;
  }
  // Is this robot contesting the ball with an opponent now?
  bool contesting(const world_model::WorldModel& world) const {
    if (!possible(world)) return false;
    for (const auto& o : world.opponents()) {
      if (at_ball(world, o.position)) return true;
    }
    return false;
  }
};

}  // namespace tacit::arbiter
