// Defend object's scripted trainer: it heads for its guard point between the attacker and
// its goal, facing the attacker, and holds that spot with the stick pushed fully from 5 cm
// off it, as a person shoved back by the attacker pushes back at once.

#include <gtest/gtest.h>

#include <cmath>

#include "tacit/teleop/demonstrator.hpp"

namespace tacit::teleop {
namespace {

// A defend-object trainer without tremble or reaction delay, defending the yellow goal
// (x = +1) against an attacker at `attacker`.
DemoCommand defend_command(Pose2 me, Vec2 attacker) {
  DemonstratorParams p;
  p.axis_noise = 0.0;
  p.reaction_delay_s = 0.0;
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), p);
  d.start_run(0.0);
  TruthSnapshot s;
  s.team = Team::kYellow;
  s.trainee = me;
  s.opponents = {Pose2{attacker.x, attacker.y, 0.0}};
  return d.command(s);
}

// The attacker at the centre spot: the guard point is 0.3 of the way out, at x = 0.7.
constexpr Vec2 kAttacker{0.0, 0.0};

TEST(DefendObjectTrainer, PushesFullyTowardsItsGuardPointFromFiveCentimetresOff) {
  // Facing the attacker (theta = pi), 6 cm behind the guard point (pushed towards the goal):
  // full ahead, no sidestep, no turn.
  const DemoCommand pushed = defend_command({0.76, 0.0, kPi}, kAttacker);
  EXPECT_DOUBLE_EQ(pushed.forward, 1.0);
  EXPECT_NEAR(pushed.strafe, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(pushed.turn, 0.0);
  // 4.5 cm off: nine tenths of the stick (steer_to's 0.2 m ramp would give under a quarter).
  EXPECT_NEAR(defend_command({0.745, 0.0, kPi}, kAttacker).forward, 0.9, 1e-9);
  // Within 4 cm of the spot it leaves the stick's translation alone.
  EXPECT_DOUBLE_EQ(defend_command({0.72, 0.0, kPi}, kAttacker).forward, 0.0);
}

TEST(DefendObjectTrainer, SidestepsOntoTheAttackersLineFacingIt) {
  // 10 cm off the attacker's line at y = 0.1: facing the attacker (theta = pi) its left is
  // field -y, so the guard point is to its left: a full sidestep left, no walk.
  const DemoCommand c = defend_command({0.7, 0.1, kPi}, kAttacker);
  EXPECT_NEAR(c.forward, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.strafe, 1.0);
  // Facing the goal instead of the attacker: it turns round (full turn).
  EXPECT_DOUBLE_EQ(std::abs(defend_command({0.7, 0.0, 0.0}, kAttacker).turn), 1.0);
}

}  // namespace
}  // namespace tacit::teleop
