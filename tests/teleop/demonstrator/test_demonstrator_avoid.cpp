// The scripted trainer's avoid object demonstrations (Fig. 2b): what it does follows from the
// obstacle's place relative to the robot (the behaviour's inputs, Table I), it reacts late
// like a person, and, driving a kinematic robot from varied starts, it passes without
// coming close enough to touch.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tacit/teleop/demonstrator.hpp"

namespace tacit::teleop {
namespace {

DemonstratorParams quiet() {
  DemonstratorParams p;
  p.axis_noise = 0;      // no tremble, so each command can be checked exactly
  p.avoid_settle_s = 0;  // and no wait at a run's start
  return p;
}

TruthSnapshot at_posed(double stamp_s, Pose2 me, Pose2 obstacle) {
  TruthSnapshot s;
  s.stamp_s = stamp_s;
  s.trainee = me;
  s.team = Team::kBlue;  // attacks towards +x
  s.opponents = {obstacle};
  return s;
}
TruthSnapshot at(double stamp_s, Pose2 me, Vec2 obstacle) {
  return at_posed(stamp_s, me, Pose2{obstacle.x, obstacle.y, 0.7});
}

// Whether two ERS-7 bodies (0.30 x 0.18 m boxes) at these poses overlap, by separating axes,
// with `margin` added to every side.
bool bodies_touch(const Pose2& a, const Pose2& b, double margin) {
  const double half_length = 0.15 + margin, half_width = 0.09 + margin;
  const Vec2 d = b.position() - a.position();
  for (const Pose2* frame : {&a, &b}) {
    for (const double axis_angle : {frame->theta, frame->theta + 0.5 * kPi}) {
      const Vec2 axis{std::cos(axis_angle), std::sin(axis_angle)};
      auto reach = [&](const Pose2& p) {  // half the box's extent along the axis
        return half_length * std::abs(std::cos(p.theta - axis_angle)) +
               half_width * std::abs(std::sin(p.theta - axis_angle));
      };
      if (std::abs(d.x * axis.x + d.y * axis.y) > reach(a) + reach(b)) return false;
    }
  }
  return true;
}

TEST(DemonstratorAvoid, BodiesTouchIsRight) {
  EXPECT_TRUE(bodies_touch({0, 0, 0}, {0.29, 0, 0}, 0));   // nose to tail, overlapping
  EXPECT_FALSE(bodies_touch({0, 0, 0}, {0.31, 0, 0}, 0));  // just apart
  EXPECT_TRUE(bodies_touch({0, 0, 0}, {0, 0.17, 0}, 0));   // side by side
  EXPECT_FALSE(bodies_touch({0, 0, 0}, {0, 0.19, 0}, 0));
  EXPECT_TRUE(bodies_touch({0, 0, 0}, {0, 0.19, 0.3}, 0));  // turned, a corner reaches
  EXPECT_TRUE(bodies_touch({0, 0, 0}, {0, 0.2, 0}, 0.02));  // within the margin
}

// The command once the trainer has watched the same scene for longer than its delay.
DemoCommand settled(Demonstrator& d, Pose2 me, Vec2 obstacle) {
  d.start_run(0.0);
  DemoCommand c;
  for (int k = 0; k < 5; ++k) c = d.command(at(0.1 * k, me, obstacle));
  return c;
}

TEST(DemonstratorAvoid, WalksStraightOnWhenNothingIsInTheWay) {
  Demonstrator d(Behavior::kAvoidObject, FieldModel{}, quiet());
  // Heading 30 deg off the goal: the trainer does not turn (no input shows the heading).
  const DemoCommand c = settled(d, {-0.8, 0.0, 0.5}, {0.6, -0.6});
  EXPECT_DOUBLE_EQ(c.forward, 1.0);
  EXPECT_DOUBLE_EQ(c.strafe, 0.0);
  EXPECT_DOUBLE_EQ(c.turn, 0.0);
}

TEST(DemonstratorAvoid, StepsAwayFromTheSideTheObstacleIsOn) {
  Demonstrator d(Behavior::kAvoidObject, FieldModel{}, quiet());
  const DemoCommand left = settled(d, {0, 0, 0}, {0.6, 0.05});  // a little to the left
  EXPECT_DOUBLE_EQ(left.strafe, -1.0);                          // step right
  EXPECT_GT(left.forward, 0.0);
  EXPECT_LT(left.forward, 1.0);
  const DemoCommand right = settled(d, {0, 0, 0}, {0.6, -0.05});
  EXPECT_DOUBLE_EQ(right.strafe, 1.0);
  // Close ahead it stops going on until the step is done; beside it, too.
  EXPECT_DOUBLE_EQ(settled(d, {0, 0, 0}, {0.3, 0.1}).forward, 0.0);
  const DemoCommand beside = settled(d, {0, 0, 0}, {0.0, 0.25});
  EXPECT_DOUBLE_EQ(beside.forward, 0.0);
  EXPECT_DOUBLE_EQ(beside.strafe, -1.0);
  // With room to pass, or once past, it walks on.
  EXPECT_DOUBLE_EQ(settled(d, {0, 0, 0}, {0.3, 0.4}).strafe, 0.0);
  EXPECT_DOUBLE_EQ(settled(d, {0, 0, 0}, {-0.4, 0.1}).strafe, 0.0);
}

TEST(DemonstratorAvoid, ReactsToWhatItSawAReactionTimeAgo) {
  DemonstratorParams p = quiet();
  p.reaction_delay_s = 0.2;
  Demonstrator d(Behavior::kAvoidObject, FieldModel{}, p);
  EXPECT_DOUBLE_EQ(d.command(at(0.0, {0, 0, 0}, {0.5, 0.9})).strafe, 0.0);
  // The obstacle is in the way from 0.1 s on; the trainer sees it 0.2 s later.
  EXPECT_DOUBLE_EQ(d.command(at(0.1, {0, 0, 0}, {0.5, 0.0})).strafe, 0.0);
  EXPECT_DOUBLE_EQ(d.command(at(0.25, {0, 0, 0}, {0.5, 0.0})).strafe, 0.0);
  EXPECT_NE(d.command(at(0.35, {0, 0, 0}, {0.5, 0.0})).strafe, 0.0);
}

// The trainer leaves the stick alone for avoid_settle_s after a run starts (the trainee is
// still finding itself), then reacts to the obstacle in the way as before.
TEST(DemonstratorAvoid, LeavesTheStickAloneWhileTheTraineeSettles) {
  DemonstratorParams p = quiet();
  p.avoid_settle_s = 1.0;
  Demonstrator d(Behavior::kAvoidObject, FieldModel{}, p);
  d.start_run(5.0);
  for (double t = 5.0; t < 5.95; t += 0.1) {
    const DemoCommand c = d.command(at(t, {0, 0, 0}, {0.5, 0.05}));
    EXPECT_DOUBLE_EQ(c.forward, 0.0) << t;
    EXPECT_DOUBLE_EQ(c.strafe, 0.0) << t;
    EXPECT_DOUBLE_EQ(c.turn, 0.0) << t;
  }
  EXPECT_DOUBLE_EQ(d.command(at(6.05, {0, 0, 0}, {0.5, 0.05})).strafe, -1.0);
}

// Drives an ideal ERS-7 (0.25 m/s forward, 0.15 m/s sideways at full command) with the
// trainer's commands, tremble and delay included, from the training scenario's starts.
TEST(DemonstratorAvoid, PassesEveryStartWithoutComingCloseEnoughToTouch) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  DemonstratorParams p;  // tremble and the default delay
  p.seed = 3;
  Demonstrator d(Behavior::kAvoidObject, FieldModel{}, p);
  const double dt = 0.02;
  for (int run = 0; run < 200; ++run) {
    Pose2 me{in(-0.85, -0.5), in(-0.35, 0.35), in(-0.35, 0.35)};
    const Pose2 obstacle{in(-0.15, 0.25), in(-0.25, 0.25), in(-kPi, kPi)};
    if (bodies_touch(me, obstacle, 0.05)) continue;  // the sim keeps starts apart
    d.start_run(0.0);
    bool touched = false;
    int steps = 0;
    for (double t = 0; !d.run_finished() && t < 20.0; t += dt, ++steps) {
      const DemoCommand c = d.command(at_posed(t, me, obstacle));
      me = me.compose({0.25 * c.forward * dt, 0.15 * c.strafe * dt, 1.6 * c.turn * dt});
      touched = touched || bodies_touch(me, obstacle, 0.02);
    }
    EXPECT_LT(steps * dt, 15.0) << "run " << run << " did not pass";
    EXPECT_FALSE(touched) << "run " << run << " came within 2 cm of the obstacle";
  }
}

}  // namespace
}  // namespace tacit::teleop
