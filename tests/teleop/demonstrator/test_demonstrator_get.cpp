// The get object trainer drives as a person drives a joystick: the stick held against its
// stop reads exactly full whatever the hand does, an axis left alone reads nothing through the
// dead zone, the hand's tremble wanders slowly instead of jumping every tick, and each run
// starts only where the trainer would place the robot (Fig. 2a).

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tacit/teleop/demonstrator.hpp"

namespace tacit::teleop {
namespace {

TruthSnapshot get_scene(double stamp_s, Pose2 me, Vec2 ball) {
  TruthSnapshot s;
  s.stamp_s = stamp_s;
  s.trainee = me;
  s.ball = ball;
  return s;
}

// A get object trainer reacting at once (so each command answers its own snapshot).
Demonstrator get_trainer(double noise, bool choose_starts = true, std::uint64_t seed = 1,
                         bool step_policy = false) {
  DemonstratorParams p;
  p.get_step_policy = step_policy;  // false: the smooth stick (full turn at 70 deg)
  p.reaction_delay_s = 0.0;
  p.axis_noise = noise;
  p.choose_starts = choose_starts;
  p.get_settle_s = 0.0;
  p.seed = seed;
  Demonstrator d(Behavior::kGetObject, FieldModel::standard(), p);
  d.start_run(0.0);
  return d;
}

// The ball `range_m` away at `bearing_deg` from a robot at the origin facing +x.
Vec2 ball_at(double range_m, double bearing_deg) {
  const double b = bearing_deg * kPi / 180.0;
  return {range_m * std::cos(b), range_m * std::sin(b)};
}

TEST(GetObjectTrainer, WalksAtFullStickStraightAtTheBallAndTurnsOnTheSpotWhenItIsWellOff) {
  Demonstrator d = get_trainer(0.0);
  const DemoCommand ahead = d.command(get_scene(0.0, {0, 0, 0}, ball_at(0.8, 0)));
  EXPECT_EQ(ahead.forward, 1.0);  // pushed against the stop
  EXPECT_EQ(ahead.strafe, 0.0);   // no sidestep: the ball is straight ahead
  EXPECT_EQ(ahead.turn, 0.0);
  // A few degrees off: inside the stick's dead zone, no correction.
  EXPECT_EQ(d.command(get_scene(0.1, {0, 0, 0}, ball_at(0.8, 5))).turn, 0.0);
  // Off to the left: a turn to the left, harder the further off, walking on.
  const DemoCommand a = d.command(get_scene(0.2, {0, 0, 0}, ball_at(0.8, 20)));
  const DemoCommand b = d.command(get_scene(0.3, {0, 0, 0}, ball_at(0.8, 40)));
  EXPECT_GT(a.turn, 0.1);
  EXPECT_GT(b.turn, a.turn);
  EXPECT_EQ(a.forward, 1.0);
  EXPECT_LT(b.forward, 1.0);
  // Well off to the right: full turn to the right on the spot.
  const DemoCommand c = d.command(get_scene(0.4, {0, 0, 0}, ball_at(0.8, -120)));
  EXPECT_EQ(c.turn, -1.0);
  EXPECT_EQ(c.forward, 0.0);
  EXPECT_FALSE(d.run_finished());
}

TEST(GetObjectTrainer, ByDefaultTurnsToTheBallFirstAndThenWalks) {
  Demonstrator d = get_trainer(0.0, true, 1, true);
  const DemoCommand ahead = d.command(get_scene(0.0, {0, 0, 0}, ball_at(0.8, 0)));
  EXPECT_DOUBLE_EQ(ahead.forward, 1.0);
  EXPECT_EQ(ahead.turn, 0.0);
  // 20 deg off: still walking nearly full, turning towards it.
  const DemoCommand a = d.command(get_scene(0.1, {0, 0, 0}, ball_at(0.8, 20)));
  EXPECT_GT(a.forward, 0.9);
  EXPECT_GT(a.turn, 0.3);
  // 60 deg off: a full turn, hardly a walk (0.2 through the dead zone).
  const DemoCommand b = d.command(get_scene(0.2, {0, 0, 0}, ball_at(0.8, 60)));
  EXPECT_EQ(b.turn, 1.0);
  EXPECT_NEAR(b.forward, 0.111, 0.01);
  // Between, the walk drops gradually (no step for the clustering to split on).
  const DemoCommand m = d.command(get_scene(0.3, {0, 0, 0}, ball_at(0.8, 30)));
  EXPECT_LT(m.forward, a.forward);
  EXPECT_GT(m.forward, b.forward);
}

TEST(GetObjectTrainer, TheTrembleCannotMoveAStickHeldAgainstItsStopNorAnAxisLeftAlone) {
  Demonstrator d = get_trainer(0.08);
  int strafe_zero = 0;
  for (int i = 0; i < 200; ++i) {
    const DemoCommand c = d.command(get_scene(0.1 * i, {0, 0, 0}, ball_at(0.8, 0)));
    EXPECT_EQ(c.forward, 1.0) << "tick " << i;
    EXPECT_LE(std::abs(c.strafe), 0.35) << "tick " << i;
    if (c.strafe == 0.0) ++strafe_zero;
  }
  // A tremble of 0.08 stays inside the dead zone (0.1) most of the time.
  EXPECT_GT(strafe_zero, 100);
}

TEST(GetObjectTrainer, TheTrembleWandersSlowlyRatherThanJumpingEveryTick) {
  // The ball held 30 degrees off: the turn axis is between its stops, so it shows the hand.
  Demonstrator d = get_trainer(0.08);
  std::vector<double> turn;
  for (int i = 0; i < 600; ++i) {
    turn.push_back(d.command(get_scene(0.1 * i, {0, 0, 0}, ball_at(0.8, 30))).turn);
  }
  double mean = 0;
  for (double t : turn) mean += t;
  mean /= static_cast<double>(turn.size());
  double var = 0, lag1 = 0;
  for (std::size_t i = 0; i < turn.size(); ++i) {
    var += (turn[i] - mean) * (turn[i] - mean);
    if (i > 0) lag1 += (turn[i] - mean) * (turn[i - 1] - mean);
  }
  ASSERT_GT(var, 0.0);  // it does tremble
  // Correlation time 0.5 s at 10 Hz: successive ticks correlate by about exp(-0.2) = 0.82.
  EXPECT_GT(lag1 / var, 0.6);
}

TEST(GetObjectTrainer, StartsOnlyWhereItWouldPlaceTheRobot) {
  Demonstrator d = get_trainer(0.0);
  // Facing away from the ball: not a walk-up start; the trainer asks for another at once.
  const DemoCommand away = d.command(get_scene(0.0, {0, 0, 0}, ball_at(0.8, 150)));
  EXPECT_TRUE(d.run_finished());
  EXPECT_EQ(away.forward, 0.0);
  EXPECT_EQ(away.turn, 0.0);
  EXPECT_EQ(d.rejected_starts(), 1);
  EXPECT_EQ(d.runs(), 0);
  // Roughly facing it from 0.8 m: taken.
  d.start_run(1.0);
  d.command(get_scene(1.0, {0, 0, 0}, ball_at(0.8, 5)));
  EXPECT_FALSE(d.run_finished());
  EXPECT_EQ(d.runs(), 1);
}

TEST(GetObjectTrainer, EveryFewRunsItPlacesTheRobotCloseWithTheBallWellOffToASide) {
  DemonstratorParams p;
  p.reaction_delay_s = 0.0;
  p.axis_noise = 0.0;
  p.get_settle_s = 0.0;
  Demonstrator d(Behavior::kGetObject, FieldModel::standard(), p);
  ASSERT_GT(p.turn_run_every, 1);
  double t = 0;
  for (int run = 1; run < p.turn_run_every; ++run) {  // walk-ups
    d.start_run(t);
    d.command(get_scene(t, {0, 0, 0}, ball_at(0.8, 0)));
    EXPECT_FALSE(d.run_finished()) << "run " << run;
    t += 10;
  }
  // The turn run: a walk-up start is turned down, a close one with the ball to a side taken.
  d.start_run(t);
  d.command(get_scene(t, {0, 0, 0}, ball_at(0.8, 0)));
  EXPECT_TRUE(d.run_finished());
  d.start_run(t + 1);
  const DemoCommand c = d.command(get_scene(t + 1, {0, 0, 0}, ball_at(0.33, 90)));
  EXPECT_FALSE(d.run_finished());
  EXPECT_EQ(c.turn, 1.0);
  EXPECT_LT(c.forward, 0.2);  // the default trainer turns hard and barely walks
  EXPECT_EQ(d.runs(), p.turn_run_every);
}

TEST(GetObjectTrainer, LeavesTheStickAloneForAMomentAfterEachStart) {
  DemonstratorParams p;
  p.reaction_delay_s = 0.0;
  p.axis_noise = 0.08;
  p.get_settle_s = 0.6;
  p.choose_starts = false;  // this start is taken, whatever it is
  Demonstrator d(Behavior::kGetObject, FieldModel::standard(), p);
  d.start_run(5.0);
  // The ball well off to the left: nothing at all (not even the tremble) while it settles.
  for (double t : {5.0, 5.2, 5.5}) {
    const DemoCommand c = d.command(get_scene(t, {0, 0, 0}, ball_at(0.4, 90)));
    EXPECT_EQ(c.forward, 0.0) << t;
    EXPECT_EQ(c.strafe, 0.0) << t;
    EXPECT_EQ(c.turn, 0.0) << t;
  }
  EXPECT_EQ(d.command(get_scene(5.7, {0, 0, 0}, ball_at(0.4, 90))).turn, 1.0);
}

TEST(GetObjectTrainer, PlayingInSomeoneElsesEpisodesItDrivesWhateverStartComes) {
  Demonstrator d = get_trainer(0.0, /*choose_starts=*/false);
  const DemoCommand c = d.command(get_scene(0.0, {0, 0, 0}, ball_at(1.5, 150)));
  EXPECT_FALSE(d.run_finished());
  EXPECT_EQ(c.turn, 1.0);
  EXPECT_EQ(d.rejected_starts(), 0);
}

}  // namespace
}  // namespace tacit::teleop
