// The scripted trainer's defend object policy (Fig. 2e): it stands between the attacker and
// its own goal, no further out than its guard, and never gives ground. Noise off, so each
// command is the policy's answer for one snapshot.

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

// Yellow defends the goal at (1, 0). The trainee at `me`, the attacker at `attacker` facing
// our goal with the ball at its nose.
TruthSnapshot yellow(Pose2 me, Vec2 attacker, double stamp_s = 0) {
  TruthSnapshot s;
  s.stamp_s = stamp_s;
  s.team = Team::kYellow;
  s.trainee = me;
  s.opponents.push_back({attacker.x, attacker.y, (Vec2{1.0, 0.0} - attacker).angle()});
  s.opponent_holds_ball.push_back(true);
  s.ball = attacker + 0.2 * Vec2{std::cos(s.opponents[0].theta), std::sin(s.opponents[0].theta)};
  return s;
}

TEST(DefendDemonstrator, OnTheLineItComesOutToItsGuardFacingTheAttacker) {
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), quiet());
  // 0.2 m from its goal, on the line to an attacker far off, facing it: it walks straight
  // out (its guard is 0.6 m out), no strafe, no turn.
  const DemoCommand c = d.command(yellow({0.8, 0.0, kPi}, {-0.6, 0.0}));
  EXPECT_GT(c.forward, 0.9);
  EXPECT_NEAR(c.strafe, 0.0, 1e-9);
  EXPECT_NEAR(c.turn, 0.0, 1e-9);
}

TEST(DefendDemonstrator, FurtherOutThanItsGuardItHoldsItsGround) {
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), quiet());
  // 0.7 m out, the attacker 0.6 m further: it neither retreats to its guard nor rushes.
  const DemoCommand c = d.command(yellow({0.3, 0.0, kPi}, {-0.3, 0.0}));
  EXPECT_NEAR(c.forward, 0.0, 1e-9);
  EXPECT_NEAR(c.strafe, 0.0, 1e-9);
}

TEST(DefendDemonstrator, WithTheAttackerOnItItPushes) {
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), quiet());
  // The attacker 0.4 m ahead walks it towards its goal: it pushes back at full speed.
  const DemoCommand c = d.command(yellow({0.6, 0.0, kPi}, {0.2, 0.0}));
  EXPECT_GT(c.forward, 0.9);
}

TEST(DefendDemonstrator, OffTheLineItStepsBackOnIt) {
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), quiet());
  // Goal side of the attacker but 0.3 m off the attacker-goal line (y = 0), facing -x: it
  // mostly strafes back onto the line (world +y is its right: negative strafe).
  const DemoCommand c = d.command(yellow({0.5, -0.3, kPi}, {-0.6, 0.0}));
  EXPECT_LT(c.strafe, -0.5);
  EXPECT_LT(std::abs(c.forward), std::abs(c.strafe));
}

TEST(DefendDemonstrator, BehindTheAttackerItGoesRoundNotThrough) {
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), quiet());
  // Behind the attacker (further from the goal than it), a little to +y, facing +x: it heads
  // for the goal side wide of the attacker, so its motion has a +y part.
  const DemoCommand c = d.command(yellow({-0.4, 0.05, 0.0}, {0.0, 0.0}));
  EXPECT_GT(c.forward, 0.5);
  EXPECT_GT(c.strafe, 0.2);
}

TEST(DefendDemonstrator, ReactsToWhatItSawAMomentAgo) {
  DemonstratorParams p = quiet();
  p.reaction_delay_s = 0.2;
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), p);
  // At its guard on the line; then the attacker jumps to the trainee's right (+y). For the
  // reaction delay the trainer still answers the old view (no strafe), then strafes.
  EXPECT_NEAR(d.command(yellow({0.4, 0.0, kPi}, {-0.6, 0.0}, 0.0)).strafe, 0.0, 1e-9);
  EXPECT_NEAR(d.command(yellow({0.4, 0.0, kPi}, {-0.6, 0.6}, 0.1)).strafe, 0.0, 1e-9);
  EXPECT_LT(d.command(yellow({0.4, 0.0, kPi}, {-0.6, 0.6}, 0.35)).strafe, -0.1);
}

TEST(DefendDemonstrator, EndsARunAfterItsLength) {
  DemonstratorParams p = quiet();
  p.defend_run_s = 5;
  Demonstrator d(Behavior::kDefendObject, FieldModel::standard(), p);
  d.start_run(0);
  d.command(yellow({0.4, 0.0, kPi}, {-0.6, 0.0}, 0.0));
  d.command(yellow({0.4, 0.0, kPi}, {-0.6, 0.0}, 4.0));
  EXPECT_FALSE(d.run_finished());
  d.command(yellow({0.4, 0.0, kPi}, {-0.6, 0.0}, 5.5));
  d.command(yellow({0.4, 0.0, kPi}, {-0.6, 0.0}, 5.8));
  EXPECT_TRUE(d.run_finished());
}

}  // namespace
}  // namespace tacit::teleop
