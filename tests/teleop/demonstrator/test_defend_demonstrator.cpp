// The scripted trainer's defend object policy (Fig. 2e): it blocks the ball from its own
// goal. Noise off, so each command is the policy's answer for one snapshot.

#include <gtest/gtest.h>

#include <cmath>

#include "tacit/teleop/demonstrator.hpp"

namespace tacit::teleop {
namespace {

DemonstratorParams quiet() {
  DemonstratorParams p;
  p.axis_noise = 0;
  return p;
}

// Yellow defends +x. The trainee at `me`, the ball at `ball`, a dribbler just behind it.
TruthSnapshot yellow(Pose2 me, Vec2 ball, double stamp_s = 0) {
  TruthSnapshot s;
  s.stamp_s = stamp_s;
  s.team = Team::kYellow;
  s.trainee = me;
  s.ball = ball;
  s.opponents.push_back({ball.x - 0.2, ball.y, 0.0});
  s.opponent_holds_ball.push_back(true);
  return s;
}

TEST(DefendDemonstrator, OnTheLineItClosesToItsStandOffFacingTheBall) {
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), quiet());
  // Between the ball and the goal at (1, 0), 0.8 m from the ball, facing it: it walks
  // straight at the ball, no strafe, no turn.
  const DemoCommand c = d.command(yellow({0.8, 0.0, kPi}, {0.0, 0.0}));
  EXPECT_GT(c.forward, 0.9);
  EXPECT_NEAR(c.strafe, 0.0, 1e-9);
  EXPECT_NEAR(c.turn, 0.0, 1e-9);
}

TEST(DefendDemonstrator, InsideTheStandOffItHoldsItsGround) {
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), quiet());
  // 0.3 m from the ball on the line: it neither retreats nor rushes.
  const DemoCommand c = d.command(yellow({0.3, 0.0, kPi}, {0.0, 0.0}));
  EXPECT_NEAR(c.forward, 0.0, 1e-9);
  EXPECT_NEAR(c.strafe, 0.0, 1e-9);
}

TEST(DefendDemonstrator, WithTheBallOnItItPushesBack) {
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), quiet());
  const DemoCommand c = d.command(yellow({0.22, 0.0, kPi}, {0.0, 0.0}));
  EXPECT_GT(c.forward, 0.9);
}

TEST(DefendDemonstrator, OffTheLineItGetsBackOnItStandingOff) {
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), quiet());
  // Goal side of the ball but 0.3 m off the ball-goal line (y = 0), facing -x: it mostly
  // strafes back onto the line (world +y is its right: negative strafe), and it does not
  // rush the ball yet.
  const DemoCommand c = d.command(yellow({0.5, -0.3, kPi}, {0.0, 0.0}));
  EXPECT_LT(c.strafe, -0.5);
  EXPECT_LT(std::abs(c.forward), std::abs(c.strafe));
}

TEST(DefendDemonstrator, BehindTheBallItGoesRoundNotThrough) {
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), quiet());
  // Behind the ball (further from the goal than it), a little to +y, facing +x: it heads
  // for the goal side wide of the ball, so its motion has a +y part.
  const DemoCommand c = d.command(yellow({-0.4, 0.05, 0.0}, {0.0, 0.0}));
  EXPECT_GT(c.forward, 0.5);
  EXPECT_GT(c.strafe, 0.2);
}

TEST(DefendDemonstrator, ReactsToWhatItSawAMomentAgo) {
  DemonstratorParams p = quiet();
  p.reaction_delay_s = 0.2;
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), p);
  // First the ball straight ahead; then it jumps to the trainee's right. For the reaction
  // delay the trainer still answers the old view (no strafe), then strafes.
  EXPECT_NEAR(d.command(yellow({0.5, 0.0, kPi}, {0.0, 0.0}, 0.0)).strafe, 0.0, 1e-9);
  EXPECT_NEAR(d.command(yellow({0.5, 0.0, kPi}, {0.0, 0.4}, 0.1)).strafe, 0.0, 1e-9);
  EXPECT_LT(d.command(yellow({0.5, 0.0, kPi}, {0.0, 0.4}, 0.35)).strafe, -0.1);
}

TEST(DefendDemonstrator, EndsARunAfterItsLength) {
  DemonstratorParams p = quiet();
  p.defend_run_s = 5;
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), p);
  d.start_run(0);
  d.command(yellow({0.5, 0.0, kPi}, {0.0, 0.0}, 0.0));
  d.command(yellow({0.5, 0.0, kPi}, {0.0, 0.0}, 4.0));
  EXPECT_FALSE(d.run_finished());
  d.command(yellow({0.5, 0.0, kPi}, {0.0, 0.0}, 5.5));
  d.command(yellow({0.5, 0.0, kPi}, {0.0, 0.0}, 5.8));
  EXPECT_TRUE(d.run_finished());
}

}  // namespace
}  // namespace tacit::teleop
