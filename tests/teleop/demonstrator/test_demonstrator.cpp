// The scripted trainer: it reacts late like a person, and in move in parallel it keeps to
// the side of its teammate it is on (crossing over, when asked to, only when that side has
// no room), drives each stick axis on its own, and waits at a run's start while the
// teammate settles.

#include <gtest/gtest.h>

#include "tacit/teleop/demonstrator.hpp"

namespace tacit::teleop {
namespace {

DemonstratorParams quiet() {
  DemonstratorParams p;
  p.axis_noise = 0.0;  // no tremble: the commands are the policy's own
  p.get_settle_s = 0.0;
  return p;
}

// A move-in-parallel trainer that reacts at once, its run started at start_s; it leaves the
// stick alone for settle_s at the run's start.
Demonstrator parallel_trainer(double settle_s = 0.0, std::uint64_t seed = 1, double start_s = 0.0,
                              bool crosses_over = false) {
  DemonstratorParams p = quiet();
  p.parallel_crosses_over = crosses_over;
  p.reaction_delay_s = 0.0;
  p.parallel_settle_s = settle_s;
  p.seed = seed;
  Demonstrator d(Behavior::kMoveInParallel, FieldModel::standard(), p);
  d.start_run(start_s);
  return d;
}

TruthSnapshot parallel_scene(double stamp_s, Pose2 me, Pose2 mate) {
  TruthSnapshot s;
  s.stamp_s = stamp_s;
  s.trainee = me;
  s.teammates = {mate};
  return s;
}

TEST(Demonstrator, ReactsToWhatItSawAReactionDelayAgo) {
  // Ticks of 1/8 s and a delay of 1/4 s, exact in binary, so no rounding decides the tick.
  DemonstratorParams p = quiet();
  p.reaction_delay_s = 0.25;
  Demonstrator d(Behavior::kGetObject, FieldModel::standard(), p);
  d.start_run(0.0);
  TruthSnapshot s;
  s.trainee = {0, 0, 0};
  s.ball = {0.8, 0.0};  // straight ahead: no turn
  for (int i = 0; i <= 3; ++i) {
    s.stamp_s = 0.125 * i;
    EXPECT_DOUBLE_EQ(d.command(s).turn, 0.0) << "tick " << i;
  }
  s.ball = {0.0, 0.8};  // from tick 4 to the left: the trainer turns two ticks later
  for (int i = 4; i <= 5; ++i) {
    s.stamp_s = 0.125 * i;
    EXPECT_DOUBLE_EQ(d.command(s).turn, 0.0) << "tick " << i;
  }
  s.stamp_s = 0.125 * 6;
  EXPECT_GT(d.command(s).turn, 0.5);
}

TEST(Demonstrator, MoveInParallelKeepsToTheSideItIsOn) {
  for (double run_seed : {1.0, 2.0, 3.0, 4.0}) {
    const auto seed = static_cast<std::uint64_t>(run_seed);
    Demonstrator d = parallel_trainer(0.0, seed);
    // Level with the teammate, 0.3 m to its left, facing up the field: the trainer moves
    // further left (strafe > 0 is to the robot's left), never across the teammate.
    const DemoCommand c = d.command(parallel_scene(0.0, {-0.2, 0.0, 0}, {-0.2, -0.3, 0}));
    EXPECT_GT(c.strafe, 0.3) << "seed " << run_seed;
    // And to the right of it, it moves further right.
    Demonstrator e = parallel_trainer(0.0, seed);
    const DemoCommand f = e.command(parallel_scene(0.0, {-0.2, -0.3, 0}, {-0.2, 0.0, 0}));
    EXPECT_LT(f.strafe, -0.3) << "seed " << run_seed;
  }
}

TEST(Demonstrator, MoveInParallelCrossesOverWhenItsSideHasNoRoom) {
  Demonstrator d = parallel_trainer(0.0, 1, 0.0, /*crosses_over=*/true);
  // The teammate walks 0.1 m from the left wall's corridor limit; the trainer, left of it,
  // has no room there and goes round to its right (strafe < 0).
  const double limit = FieldModel::standard().half_width() - 0.15;  // 0.05 m of room left
  const DemoCommand c = d.command(parallel_scene(0.0, {0.0, limit, 0}, {-0.5, limit - 0.15, 0}));
  EXPECT_LT(c.strafe, 0.0);
}

TEST(Demonstrator, MoveInParallelKeepsToItsSideByTheWallByDefault) {
  Demonstrator d = parallel_trainer();
  // The same scene with the default trainer: it never strafes at its teammate; it pushes
  // out towards the trained distance, the wall holding it.
  const double limit = FieldModel::standard().half_width() - 0.15;
  const DemoCommand c = d.command(parallel_scene(0.0, {0.0, limit, 0}, {-0.5, limit - 0.15, 0}));
  EXPECT_DOUBLE_EQ(c.strafe, 1.0);
}

TEST(Demonstrator, MoveInParallelPushesOutWhenTheWallLeavesTooLittleRoom) {
  Demonstrator d = parallel_trainer();
  // The teammate walks 0.2 m left of centre; the trainer, left of it against the wall
  // (0.45 m beside it, room enough to stay on this side), still strafes out towards the
  // trained 0.6 m: the case-base sees no wall, and a centred stick here would teach it to be
  // content 0.45 m beside in the open field too.
  const double wall = FieldModel::standard().half_width() - 0.1;
  const DemoCommand c = d.command(parallel_scene(0.0, {0.0, wall, 0}, {0.0, wall - 0.45, 0}));
  EXPECT_DOUBLE_EQ(c.strafe, 1.0);
}

TEST(Demonstrator, MoveInParallelCorrectsTheSideWithoutGivingUpSpeed) {
  Demonstrator d = parallel_trainer();
  // Level with the teammate but 0.3 m too close, facing up the field: full ahead (it walks at
  // full speed too) and full strafe out at the same time.
  const DemoCommand level = d.command(parallel_scene(0.0, {-0.2, 0.3, 0}, {-0.2, 0.0, 0}));
  EXPECT_DOUBLE_EQ(level.forward, 1.0);
  EXPECT_DOUBLE_EQ(level.strafe, 1.0);
  // Behind it at the right distance: full ahead, no side step.
  const DemoCommand behind = d.command(parallel_scene(0.1, {-0.6, 0.6, 0}, {-0.2, 0.0, 0}));
  EXPECT_DOUBLE_EQ(behind.forward, 1.0);
  EXPECT_NEAR(behind.strafe, 0.0, 1e-9);
  // Well ahead of it: back (forward < 0).
  const DemoCommand ahead = d.command(parallel_scene(0.2, {0.3, 0.6, 0}, {-0.2, 0.0, 0}));
  EXPECT_LT(ahead.forward, 0.0);
}

TEST(Demonstrator, MoveInParallelLeavesTheStickAloneWhileTheTeammateSettles) {
  Demonstrator d = parallel_trainer(1.0, 1, 10.0);
  // Far behind the teammate: from the run's first tick (10.0) to 1 s on, nothing at all.
  TruthSnapshot far_behind = parallel_scene(10.0, {-0.8, 0.3, 0}, {0.0, 0.0, 0});
  for (double t : {10.0, 10.5, 10.9}) {
    far_behind.stamp_s = t;
    const DemoCommand early = d.command(far_behind);
    EXPECT_EQ(early.forward, 0.0) << t;
    EXPECT_EQ(early.strafe, 0.0) << t;
    EXPECT_EQ(early.turn, 0.0) << t;
  }
  far_behind.stamp_s = 11.0;
  EXPECT_GT(d.command(far_behind).forward, 0.5);
}

// Go sideline (Fig. 2c), each stick axis on its own: well inside the corridor line it walks
// full ahead and full sideways towards the nearer side line, facing up the field; on the
// line it only walks ahead. Everything follows from the behaviour's inputs (Table I: the
// heading off the reference angle and R_Y).
TEST(Demonstrator, GoSidelineStrafesFullyToTheNearerCorridorWhileWalkingAhead) {
  DemonstratorParams p = quiet();
  p.reaction_delay_s = 0.0;
  Demonstrator d(Behavior::kGoSideline, FieldModel::standard(), p);
  d.start_run(0.0);
  TruthSnapshot s;
  s.trainee = {-0.5, 0.2, 0.0};  // left of centre: the left side line (+y)
  DemoCommand c = d.command(s);
  EXPECT_DOUBLE_EQ(c.forward, 1.0);
  EXPECT_DOUBLE_EQ(c.strafe, 1.0);
  EXPECT_DOUBLE_EQ(c.turn, 0.0);
  s.stamp_s = 0.1;
  s.trainee = {-0.3, -0.1, 0.0};  // right of centre: the right side line
  EXPECT_DOUBLE_EQ(d.command(s).strafe, -1.0);
  s.stamp_s = 0.2;
  s.trainee = {-0.1, p.sideline_y_m, 0.0};  // on the corridor line
  c = d.command(s);
  EXPECT_DOUBLE_EQ(c.forward, 1.0);
  EXPECT_NEAR(c.strafe, 0.0, 1e-9);
  s.stamp_s = 0.3;
  s.trainee = {-0.1, 0.3, 0.6};  // turned left: it turns back to face up the field
  EXPECT_LT(d.command(s).turn, -0.5);
}

}  // namespace
}  // namespace tacit::teleop
