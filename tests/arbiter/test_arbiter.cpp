// The arbiter: parallel blending, sequences, overrides, avoid collision, explanations, and
// the learnt-behaviour controller as a one-member parallel set. Every behaviour runs on a
// one-case case-base, so its output is known exactly.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arbiter_fixtures.hpp"
#include "tacit/arbiter/arbiter.hpp"
#include "tacit/arbiter/controller.hpp"
#include "tacit/arbiter/learnt_behavior_controller.hpp"

namespace tacit::arbiter {
namespace {

using cbr::Behavior;
using cbr::Output;
using test::fill;
using test::TempDir;
using test::WorldBuilder;

// Case-bases with recognisable outputs, and the behaviours section that binds them.
class ArbiterTest : public ::testing::Test {
 protected:
  ArbiterTest() {
    paths_["toward"] = dir_.case_base("toward.csv", Behavior::kGetObject, {1, 0, 0, 0});
    paths_["spin"] = dir_.case_base("spin.csv", Behavior::kGetObject, {0, 0, 1, 0});
    paths_["kick"] = dir_.case_base("kick.csv", Behavior::kGetObject, {0.5, 0, 0, 1});
    paths_["sideline"] = dir_.case_base("sideline.csv", Behavior::kGoSideline, {0, 1, 0.5, 0});
    paths_["avoid"] = dir_.case_base("avoid.csv", Behavior::kAvoidObject, {0, -1, 0, 0});
    paths_["ram"] = dir_.case_base("ram.csv", Behavior::kAvoidObject, {1, 0, 0, 0});
    paths_["parallel"] = dir_.case_base("parallel.csv", Behavior::kMoveInParallel, {-1, 0, 0, 0});
    paths_["defend"] = dir_.case_base("defend.csv", Behavior::kDefendObject, {0, 1, 0, 0});
  }

  // `layers` is YAML for the layers: list, indented by two spaces.
  std::unique_ptr<Controller> make(const std::string& layers, const std::string& extra =
                                                                  "avoid_collision: {enabled: "
                                                                  "false}\n") const {
    std::string text =
        "controller: arbiter\n"
        "behaviors:\n"
        "  get_ball: {name: get_object, casebase: {toward}, bind: {object: ball}}\n"
        "  get_goal: {name: get_object, casebase: {spin}, bind: {object: enemy_goal}}\n"
        "  shoot:    {name: get_object, casebase: {kick}, bind: {object: enemy_goal}}\n"
        "  sideline: {name: go_sideline, casebase: {sideline}}\n"
        "  avoid:    {name: avoid_object, casebase: {avoid}, bind: {object: nearest_robot}}\n"
        "  ram:      {name: avoid_object, casebase: {ram}, bind: {object: nearest_robot}}\n"
        "  parallel: {name: move_in_parallel, casebase: {parallel},"
        " bind: {object: nearest_teammate}}\n"
        "  defend:   {name: defend_object, casebase: {defend},"
        " bind: {object1: own_goal, object2: ball}}\n"
        "layers:\n" +
        layers + extra;
    for (const auto& [key, path] : paths_) text = fill(text, key, path);
    return make_controller(ConfigNode::from_string(text, "agent.yaml"));
  }

  TempDir dir_;
  std::map<std::string, std::string> paths_;
};

void expect_command(const Decision& d, double forward, double strafe, double turn) {
  EXPECT_NEAR(d.forward, forward, 1e-12);
  EXPECT_NEAR(d.strafe, strafe, 1e-12);
  EXPECT_NEAR(d.turn, turn, 1e-12);
}

TEST_F(ArbiterTest, ParallelIsTheWeightedAverageOfTheActiveMembers) {
  const auto arbiter = make(
      "  - parallel:\n"
      "      - {behavior: get_ball, weight: 1}\n"
      "      - {behavior: sideline, weight: 3}\n"
      "      - {behavior: get_goal, when: has_ball, weight: 4}\n");
  EXPECT_STREQ(arbiter->name(), "arbiter");
  const Decision d = arbiter->decide(WorldBuilder().ball({0.5, 0}).build());
  // (1, 0, 0) * 1/4 + (0, 1, 0.5) * 3/4
  expect_command(d, 0.25, 0.75, 0.375);
  EXPECT_EQ(d.action, Action::kNone);
  ASSERT_EQ(d.activation_count, 2u);
  EXPECT_EQ(d.activations[0].name, "get_object");
  EXPECT_EQ(d.activations[0].bound_object, "ball");
  EXPECT_DOUBLE_EQ(d.activations[0].weight, 0.25);
  EXPECT_EQ(d.activations[0].case_id, 1);
  EXPECT_DOUBLE_EQ(d.activations[0].case_distance, 50.0);  // O_rho 50 cm from the case's 0
  EXPECT_EQ(d.activations[1].name, "go_sideline");
  EXPECT_EQ(d.activations[1].bound_object, "sideline");
  EXPECT_DOUBLE_EQ(d.activations[1].weight, 0.75);

  // Holding the ball, the third member joins: (1,0,0)*1 + (0,1,0.5)*3 + (0,0,1)*4, over 8.
  const Decision held = arbiter->decide(WorldBuilder().holding_ball().build());
  expect_command(held, 1.0 / 8, 3.0 / 8, 5.5 / 8);
  ASSERT_EQ(held.activation_count, 3u);
  EXPECT_EQ(held.activations[2].bound_object, "enemy_goal");
  EXPECT_DOUBLE_EQ(held.activations[2].weight, 0.5);
}

TEST_F(ArbiterTest, TheActionIsTheHeaviestActiveMembersThatHasOne) {
  const auto arbiter = make(
      "  - parallel:\n"
      "      - {behavior: shoot, weight: 1}\n"
      "      - {behavior: sideline, weight: 5}\n");
  const Decision d = arbiter->decide(WorldBuilder().holding_ball().build());
  EXPECT_EQ(d.action, Action::kKick);  // the heavier member proposes none
  expect_command(d, 0.5 / 6, 5.0 / 6, 2.5 / 6);
}

TEST_F(ArbiterTest, MembersWithoutTheirObjectAreListedButLeftOut) {
  const auto arbiter = make(
      "  - parallel:\n"
      "      - {behavior: parallel}\n"
      "      - {behavior: sideline}\n");
  const Decision alone = arbiter->decide(WorldBuilder().build());  // no teammate known
  expect_command(alone, 0, 1, 0.5);
  ASSERT_EQ(alone.activation_count, 2u);
  EXPECT_EQ(alone.activations[0].name, "move_in_parallel");
  EXPECT_EQ(alone.activations[0].weight, 0.0);
  EXPECT_EQ(alone.activations[1].weight, 1.0);

  const Decision with_mate = arbiter->decide(WorldBuilder().teammate("r2", {0, 0.5, 0}).build());
  expect_command(with_mate, -0.5, 0.5, 0.25);
}

TEST_F(ArbiterTest, DefendObjectLooksForTheBallItDefendsAgainst) {
  // Without what it defends against, the defender turns its back to what it defends (the own
  // goal, blue's at -x) and stands there while the head pans: it comes from the far side.
  const auto arbiter = make("  - parallel: [{behavior: defend}]\n");
  expect_command(arbiter->decide(WorldBuilder({0, 0, 0}).build()), 0, 0, 0);
  expect_command(arbiter->decide(WorldBuilder({0, 0, 0.4}).build()), 0, 0, 0);  // near enough
  const Decision facing_goal = arbiter->decide(WorldBuilder({0, 0, kPi}).build());
  EXPECT_DOUBLE_EQ(std::abs(facing_goal.turn), BoundBehavior::kSearchTurn);  // either way
  EXPECT_EQ(facing_goal.forward, 0.0);
  expect_command(arbiter->decide(WorldBuilder({0, 0, kPi / 2}).build()), 0, 0,
                 -BoundBehavior::kSearchTurn);  // the goal on its left: turns right
  expect_command(arbiter->decide(WorldBuilder({0, 0, -kPi / 2}).build()), 0, 0,
                 BoundBehavior::kSearchTurn);
  expect_command(arbiter->decide(WorldBuilder().ball({0.5, 0}).build()), 0, 1, 0);
}

TEST_F(ArbiterTest, GetObjectLooksForAnUnknownObject) {
  const auto arbiter = make("  - parallel: [{behavior: get_ball}]\n");
  const Decision d = arbiter->decide(WorldBuilder().build());
  expect_command(d, 0, 0, BoundBehavior::kSearchTurn);
  ASSERT_EQ(d.activation_count, 1u);
  EXPECT_EQ(d.activations[0].case_id, -1);
  EXPECT_EQ(d.activations[0].weight, 1.0);
}

TEST_F(ArbiterTest, NothingActiveStands) {
  const auto arbiter = make("  - parallel: [{behavior: get_ball, when: false}]\n");
  const Decision d = arbiter->decide(WorldBuilder().ball({0.5, 0}).build());
  expect_command(d, 0, 0, 0);
  ASSERT_EQ(d.activation_count, 1u);
  EXPECT_EQ(d.activations[0].name, "idle");
}

TEST_F(ArbiterTest, SequenceAdvancesOnCompletionAndRestartsOnReset) {
  auto controller = make(
      "  - sequence:\n"
      "      - {behavior: get_ball, until: has_ball}\n"
      "      - {behavior: get_goal, until: \"goal_within(0.3)\"}\n");
  auto& arbiter = dynamic_cast<Arbiter&>(*controller);
  const auto searching = WorldBuilder().ball({0.5, 0}).build();
  const auto holding = WorldBuilder().holding_ball().build();
  const auto at_goal = WorldBuilder({0.8, 0, 0}).holding_ball().build();

  expect_command(arbiter.decide(searching), 1, 0, 0);  // step 1: get the ball
  EXPECT_EQ(arbiter.sequence_step(0), 0u);
  expect_command(arbiter.decide(searching), 1, 0, 0);
  const Decision to_goal = arbiter.decide(holding);  // got it: step 2, to the goal
  expect_command(to_goal, 0, 0, 1);
  EXPECT_EQ(to_goal.activations[0].bound_object, "enemy_goal");
  EXPECT_EQ(arbiter.sequence_step(0), 1u);
  // Steps only advance: losing the ball does not go back.
  expect_command(arbiter.decide(searching), 0, 0, 1);
  // At the goal the sequence is done and contributes nothing.
  const Decision done = arbiter.decide(at_goal);
  expect_command(done, 0, 0, 0);
  EXPECT_EQ(done.activations[0].name, "idle");
  EXPECT_EQ(arbiter.sequence_step(0), 2u);
  expect_command(arbiter.decide(searching), 0, 0, 0);

  arbiter.reset();  // a new episode
  EXPECT_EQ(arbiter.sequence_step(0), 0u);
  expect_command(arbiter.decide(searching), 1, 0, 0);

  // Steps already complete are skipped in one period.
  arbiter.reset();
  expect_command(arbiter.decide(holding), 0, 0, 1);
  EXPECT_EQ(arbiter.sequence_step(0), 1u);
}

TEST_F(ArbiterTest, SequenceStepGoesBackWhenItsBackWhenHolds) {
  auto controller = make(
      "  - sequence:\n"
      "      - {behavior: get_ball, until: has_ball}\n"
      "      - {behavior: get_goal, until: \"goal_within(0.3)\", back_when: \"not has_ball\"}\n");
  auto& arbiter = dynamic_cast<Arbiter&>(*controller);
  const auto searching = WorldBuilder().ball({0.5, 0}).build();
  const auto holding = WorldBuilder().holding_ball().build();
  const auto at_goal = WorldBuilder({0.8, 0, 0}).holding_ball().build();

  expect_command(arbiter.decide(holding), 0, 0, 1);  // step 2 at once: already holding
  EXPECT_EQ(arbiter.sequence_step(0), 1u);
  // The ball is lost on the way: back to getting it, for this period and until it is held.
  expect_command(arbiter.decide(searching), 1, 0, 0);
  EXPECT_EQ(arbiter.sequence_step(0), 0u);
  expect_command(arbiter.decide(searching), 1, 0, 0);
  EXPECT_EQ(arbiter.sequence_step(0), 0u);
  expect_command(arbiter.decide(holding), 0, 0, 1);
  EXPECT_EQ(arbiter.sequence_step(0), 1u);
  // A finished sequence stays finished: back_when is only the current step's.
  expect_command(arbiter.decide(at_goal), 0, 0, 0);
  EXPECT_EQ(arbiter.sequence_step(0), 2u);
  expect_command(arbiter.decide(searching), 0, 0, 0);
  EXPECT_EQ(arbiter.sequence_step(0), 2u);
}

TEST_F(ArbiterTest, SequenceAndParallelBlend) {
  const auto arbiter = make(
      "  - sequence: [{behavior: get_ball, until: has_ball}, {behavior: get_goal, weight: 3}]\n"
      "  - parallel: [{behavior: sideline, when: has_ball}]\n");
  expect_command(arbiter->decide(WorldBuilder().ball({0.5, 0}).build()), 1, 0, 0);
  // (0, 0, 1) * 3/4 + (0, 1, 0.5) * 1/4
  expect_command(arbiter->decide(WorldBuilder().holding_ball().build()), 0, 0.25, 0.875);
}

TEST_F(ArbiterTest, OverrideTakesControlWhenTriggeredAndReleasesAfter) {
  auto controller = make(
      "  - parallel: [{behavior: get_ball}]\n"
      "  - override: {behavior: avoid, when: \"obstacle_ahead(0.5)\"}\n");
  auto& arbiter = dynamic_cast<Arbiter&>(*controller);
  const auto clear = WorldBuilder().ball({0.8, 0}).build();
  const auto blocked = WorldBuilder().ball({0.8, 0}).opponent({0.4, 0}).build();

  expect_command(arbiter.decide(clear), 1, 0, 0);
  EXPECT_FALSE(arbiter.override_triggered(1));
  // Walking forward with an opponent 40 cm ahead: avoid object drives alone.
  const Decision d = arbiter.decide(blocked);
  EXPECT_TRUE(arbiter.override_triggered(1));
  expect_command(d, 0, -1, 0);
  ASSERT_EQ(d.activation_count, 1u);
  EXPECT_EQ(d.activations[0].name, "avoid_object");
  EXPECT_EQ(d.activations[0].bound_object, "nearest_robot");
  EXPECT_EQ(d.activations[0].weight, 1.0);
  // The obstacle is gone: released, back to the blend.
  expect_command(arbiter.decide(clear), 1, 0, 0);
  EXPECT_FALSE(arbiter.override_triggered(1));

  // A new episode releases a triggered override.
  expect_command(arbiter.decide(blocked), 0, -1, 0);
  arbiter.reset();
  EXPECT_FALSE(arbiter.override_triggered(1));
  expect_command(arbiter.decide(clear), 1, 0, 0);
}

TEST_F(ArbiterTest, OverrideWithAWallMarginStepsAwayFromTheWall) {
  auto controller = make(
      "  - parallel: [{behavior: get_ball}]\n"
      "  - override: {behavior: avoid, when: \"obstacle_ahead(0.5)\", wall_margin_m: 0.3,\n"
      "               until: \"not distance_below(nearest_robot, 0.6)\"}\n");
  auto& arbiter = dynamic_cast<Arbiter&>(*controller);
  // Avoid object steps right (strafe -1). In the open field it does.
  expect_command(arbiter.decide(WorldBuilder().ball({0.8, 0}).opponent({0.4, 0}).build()), 0, -1,
                 0);
  arbiter.reset();
  // 0.15 m from the right-hand wall (y = -0.75), facing +x: the step right is taken left.
  const auto walled = WorldBuilder({0, -0.6, 0}).ball({0.8, -0.6}).opponent({0.4, -0.6}).build();
  expect_command(arbiter.decide(walled), 0, 1, 0);
  EXPECT_TRUE(arbiter.override_triggered(1));
  // Once it has met the wall, the reversal holds while triggered, also just outside the margin
  // (no stepping back and forth across it).
  const auto outside = WorldBuilder({0, -0.4, 0}).ball({0.8, -0.4}).opponent({0.4, -0.4}).build();
  expect_command(arbiter.decide(outside), 0, 1, 0);
  // Released, the next trigger starts afresh.
  expect_command(arbiter.decide(WorldBuilder({0, -0.4, 0}).ball({0.8, -0.4}).build()), 1, 0, 0);
  EXPECT_FALSE(arbiter.override_triggered(1));
  expect_command(arbiter.decide(outside), 0, -1, 0);
  arbiter.reset();
  // Facing -x near the +y wall, the robot's right is +y: reversed too, in the field frame.
  const auto turned = WorldBuilder({0, 0.6, kPi}).ball({-0.8, 0.6}).opponent({-0.4, 0.6}).build();
  expect_command(arbiter.decide(turned), 0, 1, 0);
}

TEST_F(ArbiterTest, OverrideWithAnUntilHoldsControlUntilThatHolds) {
  auto controller = make(
      "  - parallel: [{behavior: get_ball}]\n"
      "  - override: {behavior: avoid, when: \"obstacle_ahead(0.5)\",\n"
      "               until: \"not distance_below(nearest_robot, 0.6)\"}\n");
  auto& arbiter = dynamic_cast<Arbiter&>(*controller);
  const auto blocked = WorldBuilder().ball({0.8, 0}).opponent({0.4, 0}).build();
  const auto beside = WorldBuilder().ball({0.8, 0}).opponent({0, -0.5}).build();
  const auto away = WorldBuilder().ball({0.8, 0}).opponent({0, -0.7}).build();

  expect_command(arbiter.decide(blocked), 0, -1, 0);
  // Now strafing right, the opponent 40 cm ahead is out of the moving direction, but still
  // within 60 cm: avoid object keeps control...
  expect_command(arbiter.decide(blocked), 0, -1, 0);
  expect_command(arbiter.decide(beside), 0, -1, 0);
  EXPECT_TRUE(arbiter.override_triggered(1));
  // ...until it is 60 cm away or more.
  expect_command(arbiter.decide(away), 1, 0, 0);
  EXPECT_FALSE(arbiter.override_triggered(1));
}

TEST_F(ArbiterTest, DefaultReleaseFollowsTheMovingDirection) {
  auto controller = make(
      "  - parallel: [{behavior: get_ball}]\n"
      "  - override: {behavior: avoid, when: \"obstacle_ahead(0.5)\"}\n");
  const auto blocked = WorldBuilder().ball({0.8, 0}).opponent({0.4, 0}).build();
  expect_command(controller->decide(blocked), 0, -1, 0);
  // Strafing right, the opponent is no longer in the moving direction: released...
  expect_command(controller->decide(blocked), 1, 0, 0);
  // ...and walking forward again, triggered again. An `until` (above) avoids this.
  expect_command(controller->decide(blocked), 0, -1, 0);
}

TEST_F(ArbiterTest, TheFirstTriggeredOverrideWins) {
  const auto arbiter = make(
      "  - override: {behavior: avoid, when: has_ball}\n"
      "  - override: {behavior: get_goal, when: true}\n");
  expect_command(arbiter->decide(WorldBuilder().holding_ball().opponent({-0.8, 0.5}).build()), 0,
                 -1, 0);
  expect_command(arbiter->decide(WorldBuilder().build()), 0, 0, 1);
  // A triggered override whose object is unknown (no robot to avoid) yields to the next.
  expect_command(arbiter->decide(WorldBuilder().holding_ball().build()), 0, 0, 1);
}

TEST_F(ArbiterTest, AvoidCollisionOverridesEverything) {
  // `ram` (an avoid object that walks straight on) has control; an opponent 25 cm ahead
  // makes the collision imminent: the analytical behaviour stops the robot.
  const auto arbiter = make(
      "  - parallel: [{behavior: get_ball}]\n"
      "  - override: {behavior: ram, when: \"obstacle_ahead(0.5)\"}\n",
      "avoid_collision: {enabled: true}\n");
  const Decision d = arbiter->decide(WorldBuilder().ball({0.8, 0}).opponent({0.25, 0}).build());
  expect_command(d, 0, 0, 0);
  ASSERT_EQ(d.activation_count, 1u);
  EXPECT_EQ(d.activations[0].name, "avoid_collision");

  // Holding the ball with a teammate straight ahead beyond the opponent: pass to it.
  const Decision pass = arbiter->decide(
      WorldBuilder().holding_ball().opponent({0.25, 0}).teammate("r2", {0.9, 0, 0}).build());
  EXPECT_EQ(pass.action, Action::kPass);
  EXPECT_EQ(pass.activations[0].bound_object, "nearest_teammate");

  // Disabled, the override drives on.
  const auto reckless = make(
      "  - parallel: [{behavior: get_ball}]\n"
      "  - override: {behavior: ram, when: \"obstacle_ahead(0.5)\"}\n");
  expect_command(reckless->decide(WorldBuilder().ball({0.8, 0}).opponent({0.25, 0}).build()), 1, 0,
                 0);
}

TEST(AvoidCollision, KeepsEveryAxisInRange) {
  // Full ahead and full left, a robot 25 cm away just behind the left (bearing 90.5 deg, in the
  // cone around the 45 deg of motion): removing the approach adds a little forward, beyond
  // full. Unclamped this was forward 1.009, which the sim rejects (in lockstep it then waited
  // for the robot's command for ever).
  const double b = 90.5 * kPi / 180.0;
  const auto world = WorldBuilder().opponent({0.25 * std::cos(b), 0.25 * std::sin(b)}).build();
  Decision proposed;
  proposed.forward = 1.0;
  proposed.strafe = 1.0;
  const auto d = avoid_collision(world, proposed, AvoidCollisionParams{});
  ASSERT_TRUE(d.has_value());
  EXPECT_LE(d->forward, 1.0);
  EXPECT_GE(d->forward, 0.99);  // what is left of the approach-free motion, clamped
  EXPECT_LT(d->strafe, 0.1);    // the part towards the robot is gone
  EXPECT_GE(d->strafe, -1.0);
}

TEST_F(ArbiterTest, HoldingTheBallAvoidCollisionLooksFurtherAheadByTheBallReach) {
  // `toward` walks straight on; an opponent 0.6 m ahead is beyond the 0.32 m trigger (also
  // with the ball, by default), but not beyond 0.32 + 0.35 m.
  const auto opponent_ahead = [](bool holding) {
    WorldBuilder w;
    w.opponent({0.6, 0}).teammate("r2", {0, -0.6, 0});
    if (holding) w.holding_ball();
    return w.ball({0.2, 0}).build();
  };
  const auto plain =
      make("  - parallel: [{behavior: get_ball}]\n", "avoid_collision: {enabled: true}\n");
  const auto reaching = make("  - parallel: [{behavior: get_ball}]\n",
                             "avoid_collision: {enabled: true, ball_reach_m: 0.35}\n");
  expect_command(plain->decide(opponent_ahead(true)), 1, 0, 0);
  expect_command(reaching->decide(opponent_ahead(false)), 1, 0, 0);
  const Decision d = reaching->decide(opponent_ahead(true));
  // Stopped, turning right towards the teammate (bearing -pi/2, turn clamped to -1); not
  // yet facing it, so no pass.
  expect_command(d, 0, 0, -1);
  EXPECT_EQ(d.action, Action::kNone);
  ASSERT_EQ(d.activation_count, 1u);
  EXPECT_EQ(d.activations[0].name, "avoid_collision");
  EXPECT_EQ(d.activations[0].bound_object, "nearest_teammate");
}

TEST_F(ArbiterTest, ClosestToTheBallAtAnOpponentTheRobotContestsItWithAContestRadius) {
  // `toward` walks straight on to the ball 0.6 m ahead, an opponent 0.31 m ahead at it (0.29 m
  // from it: it holds the ball, or is about to). By default the robot stops for the opponent;
  // with the arbiter's contest_ball_m it walks on into the ball.
  const auto at_the_ball = [](Vec2 opponent, bool teammate_nearer) {
    WorldBuilder w;
    w.ball({0.6, 0}).opponent(opponent);
    if (teammate_nearer) w.teammate("r2", {0.55, 0.12, 0});  // 0.13 m from the ball
    return w.build();
  };
  const auto plain =
      make("  - parallel: [{behavior: get_ball}]\n", "avoid_collision: {enabled: true}\n");
  const auto contesting = make("  - parallel: [{behavior: get_ball}]\n",
                               "avoid_collision: {enabled: true}\ncontest_ball_m: 0.3\n");
  expect_command(plain->decide(at_the_ball({0.31, 0}, false)), 0, 0, 0);
  expect_command(contesting->decide(at_the_ball({0.31, 0}, false)), 1, 0, 0);
  // A teammate nearer the ball goes for it; this robot stops for the opponent as before.
  expect_command(contesting->decide(at_the_ball({0.31, 0}, true)), 0, 0, 0);
  // An opponent in the way (0.29 m off, 0.54 rad right) but away from the ball (0.38 m from
  // it) is still stopped for: the robot slides past it.
  const Decision away = contesting->decide(at_the_ball({0.25, -0.15}, false));
  ASSERT_EQ(away.activation_count, 1u);
  EXPECT_EQ(away.activations[0].name, "avoid_collision");
  EXPECT_LT(away.forward, 0.5);
}

TEST_F(ArbiterTest, TheContestRadiusAlsoDecidesContestingBallInTheLayers) {
  // One setting for both: the override "obstacle_ahead(0.5) and not contesting_ball" (avoid
  // object's strafe) stays off exactly when avoid collision walks on into the ball.
  const auto arbiter = make(
      "  - parallel: [{behavior: get_ball}]\n"
      "  - override: {behavior: avoid, when: \"obstacle_ahead(0.5) and not contesting_ball\"}\n",
      "avoid_collision: {enabled: true}\ncontest_ball_m: 0.3\n");
  const auto world = [](Vec2 ball) { return WorldBuilder().ball(ball).opponent({0.4, 0}).build(); };
  expect_command(arbiter->decide(world({0.6, 0})), 1, 0, 0);  // opponent 0.2 m from the ball
  arbiter->reset();
  // 0.4 m from the ball: avoid object steps aside, and avoid collision is not triggered.
  expect_command(arbiter->decide(world({0.8, 0})), 0, -1, 0);
}

TEST_F(ArbiterTest, ContestingTheRobotGoesRoundAnOpponentBesideItsBallUnlessThatScores) {
  // `toward` walks straight on; the ball 0.22 m ahead-left, an opponent at it (within 0.3 m).
  // Behind its ball as the robot sees it, the opponent is walked into; beside it (bearings
  // 0.84 rad apart, over contest_cone_rad 0.6), it is slid past as any robot in the way, so
  // the robot goes round its body to the ball. From these spots the line through the ball
  // meets the goal line (x = 1) at y = 0.5, beside the mouth.
  const auto layout = [](Vec2 opponent) {
    return WorldBuilder().ball({0.2, 0.1}).opponent(opponent).build();
  };
  const auto contesting = make("  - parallel: [{behavior: get_ball}]\n",
                               "avoid_collision: {enabled: true}\ncontest_ball_m: 0.3\n");
  const auto coned = make("  - parallel: [{behavior: get_ball}]\n",
                          "avoid_collision: {enabled: true, contest_cone_rad: 0.6}\n"
                          "contest_ball_m: 0.3\n");
  const Vec2 behind{0.26, 0.13}, beside{0.25, -0.1};
  expect_command(contesting->decide(layout(behind)), 1, 0, 0);
  expect_command(contesting->decide(layout(beside)), 1, 0, 0);  // without the cone: into it
  expect_command(coned->decide(layout(behind)), 1, 0, 0);
  const Decision slid = coned->decide(layout(beside));
  EXPECT_LT(slid.forward, 0.5);  // no longer walking into the opponent ...
  EXPECT_GT(slid.strafe, 0.2);   // ... but sideways, away from it
  ASSERT_EQ(slid.activation_count, 1u);
  EXPECT_EQ(slid.activations[0].name, "avoid_collision");
  // The same layout nearer the goal, where walking on carries the ball into the mouth: the
  // opponent beside its ball (0.66 rad apart) is walked into.
  const Decision pushed =
      coned->decide(WorldBuilder({0.5, 0, 0}).ball({0.7, 0}).opponent({0.72, -0.17}).build());
  expect_command(pushed, 1, 0, 0);
}

TEST_F(ArbiterTest, HoldingTheBallAvoidCollisionWatchesTheBallConeForADefenderAtTheSide) {
  // `toward` walks straight on; the defender 0.3 m away at 80 deg left, about to pin the holder
  // against the sideline, is outside the 0.8 rad cone but inside a 1.6 rad holder's cone.
  const double b = 80.0 * kPi / 180.0;
  const auto pinned = [&](bool holding) {
    WorldBuilder w;
    w.opponent({0.3 * std::cos(b), 0.3 * std::sin(b)}).teammate("r2", {-0.2, 0.8, 0});
    if (holding) w.holding_ball();
    return w.ball({0.2, 0}).build();
  };
  const auto plain =
      make("  - parallel: [{behavior: get_ball}]\n", "avoid_collision: {enabled: true}\n");
  const auto wide = make("  - parallel: [{behavior: get_ball}]\n",
                         "avoid_collision: {enabled: true, ball_cone_rad: 1.6}\n");
  expect_command(plain->decide(pinned(true)), 1, 0, 0);
  expect_command(wide->decide(pinned(false)), 1, 0, 0);  // without the ball: the plain cone
  const Decision d = wide->decide(pinned(true));
  expect_command(d, 0, 0, 1);  // stopped, turning left to the teammate behind the left
  ASSERT_EQ(d.activation_count, 1u);
  EXPECT_EQ(d.activations[0].bound_object, "nearest_teammate");
}

TEST_F(ArbiterTest, CommittedToAPassTheHolderTurnsOnUntilItPasses) {
  // The opponent straight ahead triggers the pass to the teammate at the left; next period the
  // opponent is gone from view (the turn took it out of the cone). Committed, the holder goes
  // on turning and passes once facing the teammate; otherwise it walks on at once.
  const auto config = [](bool commit) {
    return std::string("avoid_collision: {enabled: true, turn_gain: 3.0, commit_to_pass: ") +
           (commit ? "true" : "false") + "}\n";
  };
  for (const bool commit : {true, false}) {
    const auto arbiter = make("  - parallel: [{behavior: get_ball}]\n", config(commit));
    const Pose2 mate{0.0, 0.8, 0};
    const Decision first = arbiter->decide(WorldBuilder()
                                               .holding_ball()
                                               .ball({0.2, 0})
                                               .opponent({0.25, 0})
                                               .teammate("r2", mate)
                                               .build());
    expect_command(first, 0, 0, 1);
    const Decision turning = arbiter->decide(
        WorldBuilder({0, 0, 0.6}).holding_ball().ball({0.2, 0}).teammate("r2", mate).build());
    if (!commit) {
      expect_command(turning, 1, 0, 0);
      continue;
    }
    EXPECT_NEAR(turning.turn, 1.0, 1e-12) << "still 0.97 rad from the teammate";
    EXPECT_EQ(turning.action, Action::kNone);
    EXPECT_EQ(turning.activations[0].name, "avoid_collision");
    const Decision pass = arbiter->decide(
        WorldBuilder({0, 0, 1.5}).holding_ball().ball({0.2, 0}).teammate("r2", mate).build());
    EXPECT_EQ(pass.action, Action::kPass);
    EXPECT_NEAR(pass.turn, 3.0 * (kPi / 2 - 1.5), 1e-9);
    // Passed: the ball is gone and the commitment with it.
    expect_command(
        arbiter->decide(WorldBuilder({0, 0, 1.5}).ball({0.6, 0}).teammate("r2", mate).build()), 1,
        0, 0);
    // A committed holder that loses the ball (the pass never made) walks on, too.
    arbiter->decide(WorldBuilder()
                        .holding_ball()
                        .ball({0.2, 0})
                        .opponent({0.25, 0})
                        .teammate("r2", mate)
                        .build());
    expect_command(
        arbiter->decide(WorldBuilder({0, 0, 0.6}).ball({0.5, 0}).teammate("r2", mate).build()), 1,
        0, 0);
  }
}

TEST_F(ArbiterTest, AHolderBlockedByAnOpponentAtItsBallPassesOnceBlockedForBlockedPassS) {
  // The holder walks on (`toward`) into an opponent whose body presses on the held ball
  // (0.19 m from the ball, in the ball cone) but whose centre is 0.34 m away, beyond the
  // 0.32 m trigger: a defender standing sideways in the goal mouth. Pressed for less than
  // blocked_pass_s (6 s) it pushes on; pressed for 6 s without a break it turns to its
  // teammate (backing off at wall_back) and passes once facing it, committed though the
  // opponent leaves the cone. A break in the contact starts the wait again.
  const Vec2 presser{0.30, -0.16};
  const Pose2 mate{0.0, 0.8, 0};
  const auto holder = [&](double now, Pose2 self = {0, 0, 0}, bool pressed = true) {
    WorldBuilder b(self);
    b.at(now).holding_ball().ball(self.position() + Vec2{0.19, 0}).teammate("r2", mate);
    if (pressed) b.opponent(presser);
    return b.build();
  };
  const std::string collision =
      "avoid_collision: {enabled: true, ball_cone_rad: 1.3, wall_back: 0.3, blocked_pass_s: 6}\n"
      "contest_ball_m: 0.3\n";
  const auto arbiter = make("  - parallel: [{behavior: get_ball}]\n", collision);
  expect_command(arbiter->decide(holder(10.0)), 1, 0, 0);
  expect_command(arbiter->decide(holder(15.9)), 1, 0, 0);  // 5.9 s: pushes on
  const Decision turning = arbiter->decide(holder(16.0));
  expect_command(turning, -0.3, 0, 1);  // the teammate 90 degrees left: full turn
  EXPECT_EQ(turning.action, Action::kNone);
  ASSERT_EQ(turning.activation_count, 1u);
  EXPECT_EQ(turning.activations[0].name, "avoid_collision");
  EXPECT_EQ(turning.activations[0].bound_object, "blocked");
  EXPECT_EQ(arbiter->decide(holder(16.5, {0, 0, 0.8}, false)).turn, 1.0);  // committed
  const Decision pass = arbiter->decide(holder(17.0, {0, 0, 1.5}, false));
  EXPECT_EQ(pass.action, Action::kPass);
  // Passed: the ball gone, it walks on; holding again, pressed, it waits the 6 s again.
  expect_command(arbiter->decide(WorldBuilder().at(17.5).ball({0.5, 0}).build()), 1, 0, 0);
  expect_command(arbiter->decide(holder(18.0)), 1, 0, 0);
  expect_command(arbiter->decide(holder(23.9)), 1, 0, 0);
  EXPECT_EQ(arbiter->decide(holder(24.0)).forward, -0.3);

  // A break in the contact (the opponent gone at 13 s) starts the wait again.
  const auto broken = make("  - parallel: [{behavior: get_ball}]\n", collision);
  expect_command(broken->decide(holder(10.0)), 1, 0, 0);
  expect_command(broken->decide(holder(13.0, {0, 0, 0}, false)), 1, 0, 0);
  expect_command(broken->decide(holder(16.0)), 1, 0, 0);
  expect_command(broken->decide(holder(21.9)), 1, 0, 0);
  EXPECT_EQ(broken->decide(holder(22.0)).forward, -0.3);

  // The same opponent 0.31 m from the ball is not pressing on it; without blocked_pass_s the
  // holder never passes for an opponent beyond the trigger.
  const auto far = make("  - parallel: [{behavior: get_ball}]\n", collision);
  const auto away = [&](double now) {
    return WorldBuilder()
        .at(now)
        .holding_ball()
        .ball({0.19, 0})
        .teammate("r2", mate)
        .opponent({0.30, -0.29})
        .build();
  };
  expect_command(far->decide(away(10.0)), 1, 0, 0);
  expect_command(far->decide(away(30.0)), 1, 0, 0);
  const auto off = make("  - parallel: [{behavior: get_ball}]\n",
                        "avoid_collision: {enabled: true, ball_cone_rad: 1.3}\n"
                        "contest_ball_m: 0.3\n");
  expect_command(off->decide(holder(10.0)), 1, 0, 0);
  expect_command(off->decide(holder(30.0)), 1, 0, 0);

  // With a pass lane (pass_lane_m) and an opponent standing in it, no pass can go: the holder
  // turns and backs off for one decision, then drops the commitment and waits again.
  const auto laned = make("  - parallel: [{behavior: get_ball}]\n",
                          "avoid_collision: {enabled: true, ball_cone_rad: 1.3, wall_back: 0.3, "
                          "blocked_pass_s: 6, pass_lane_m: 0.2}\n"
                          "contest_ball_m: 0.3\n");
  const auto in_lane = [&](double now, Pose2 self = {0, 0, 0}) {
    WorldBuilder b(self);
    b.at(now).holding_ball().ball(self.position() + Vec2{0.19, 0}).teammate("r2", mate);
    b.opponent(presser).opponent({0.0, 0.4});
    return b.build();
  };
  expect_command(laned->decide(in_lane(10.0)), 1, 0, 0);
  EXPECT_EQ(laned->decide(in_lane(16.0)).forward, -0.3);
  const Decision facing = laned->decide(in_lane(16.5, {0, 0, 1.5}));
  EXPECT_NE(facing.action, Action::kPass) << "passed into the opponent in the lane";
  EXPECT_NE(facing.activations[0].bound_object, "blocked") << "still backing off, committed";
}

TEST_F(ArbiterTest, HoldingTheBallTheHolderPassesBackNoFurtherThanPassMaxBehind) {
  // An opponent 0.25 m ahead; the teammate 0.5 m behind (towards the own goal) and to the left.
  const auto world = [](double mate_x) {
    return WorldBuilder({0.2, 0, 0})
        .holding_ball()
        .ball({0.4, 0})
        .opponent({0.45, 0})
        .teammate("r2", {mate_x, 0.4, 0})
        .build();
  };
  const auto any =
      make("  - parallel: [{behavior: get_ball}]\n", "avoid_collision: {enabled: true}\n");
  const auto forward = make("  - parallel: [{behavior: get_ball}]\n",
                            "avoid_collision: {enabled: true, pass_max_behind_m: 0.1}\n");
  EXPECT_EQ(any->decide(world(-0.3)).activations[0].bound_object, "nearest_teammate");
  // The teammate too far back: no pass, the robot stops walking into the opponent.
  const Decision back = forward->decide(world(-0.3));
  ASSERT_EQ(back.activation_count, 1u);
  EXPECT_EQ(back.activations[0].name, "avoid_collision");
  EXPECT_EQ(back.activations[0].bound_object, "nearest_robot");
  expect_command(back, 0, 0, 0);
  // Level with the holder, or up the field: it passes.
  EXPECT_EQ(forward->decide(world(0.15)).activations[0].bound_object, "nearest_teammate");
  EXPECT_EQ(forward->decide(world(0.8)).activations[0].bound_object, "nearest_teammate");
}

TEST_F(ArbiterTest, HoldingTheBallTheHolderDoesNotPassThroughAnOpponent) {
  const auto world = [](Pose2 mate, Pose2 self = {0, 0, 0}) {
    return WorldBuilder(self)
        .holding_ball()
        .ball({0.2, 0})
        .opponent({0.25, 0})
        .teammate("r2", mate)
        .build();
  };
  const auto blind =
      make("  - parallel: [{behavior: get_ball}]\n", "avoid_collision: {enabled: true}\n");
  const auto careful =
      make("  - parallel: [{behavior: get_ball}]\n",
           "avoid_collision: {enabled: true, pass_lane_m: 0.2, commit_to_pass: true}\n");
  // The teammate beyond the opponent: the plain holder passes into it, the careful one slides.
  const Decision into = blind->decide(world({0.8, 0.1, 0}));
  EXPECT_EQ(into.action, Action::kPass);
  const Decision slide = careful->decide(world({0.8, 0.1, 0}));
  EXPECT_EQ(slide.action, Action::kNone);
  EXPECT_EQ(slide.activations[0].bound_object, "nearest_robot");
  // Off to the left, the lane is clear: turn to pass.
  EXPECT_EQ(careful->decide(world({0, 0.8, 0})).activations[0].bound_object, "nearest_teammate");
  // Committed and facing the teammate, it holds the pass while the opponent is in the lane.
  const Decision held = careful->decide(world({0, 0.8, 0}, {0, 0, 1.5}));
  EXPECT_EQ(held.action, Action::kPass);  // the opponent at (0.25, 0) is off the lane
  careful->decide(world({0, 0.8, 0}));
  const Decision wait = careful->decide(WorldBuilder({0, 0, 1.5})
                                            .holding_ball()
                                            .ball({0, 0.2})
                                            .opponent({0.05, 0.4})
                                            .teammate("r2", {0, 0.8, 0})
                                            .build());
  EXPECT_EQ(wait.action, Action::kNone);
  EXPECT_EQ(wait.activations[0].bound_object, "nearest_teammate");
}

TEST_F(ArbiterTest, HoldingTheBallAgainstAWallTheHolderPassesOrBacksOff) {
  // The field is 2 x 1.5 m (walls at x = +-1, y = +-0.75; the goal mouth |y| < 0.25). The
  // holder walks (`toward`) into the corner by the enemy goal, facing -40 deg: its ball, 0.195 m
  // ahead, is 0.04 m off the sideline. No robot is near.
  const double a = -40.0 * kPi / 180.0;
  const Pose2 corner{0.80, -0.58, a};
  const auto world = [&](Pose2 self, bool holding, std::optional<Pose2> mate) {
    WorldBuilder w(self);
    if (holding) w.holding_ball();
    if (mate) w.teammate("r2", *mate);
    return w.ball(self.to_world({0.195, 0})).build();
  };
  const auto plain =
      make("  - parallel: [{behavior: get_ball}]\n", "avoid_collision: {enabled: true}\n");
  const auto walls = make("  - parallel: [{behavior: get_ball}]\n",
                          "avoid_collision: {enabled: true, wall_clearance_m: 0.05, "
                          "wall_back: 0.5}\n");
  expect_command(plain->decide(world(corner, true, std::nullopt)), 1, 0, 0);
  expect_command(walls->decide(world(corner, false, std::nullopt)), 1, 0, 0);  // no ball
  // No one to pass to: it walks back off the wall (turning as proposed: not at all here).
  const Decision back = walls->decide(world(corner, true, std::nullopt));
  expect_command(back, -0.5, 0, 0);
  ASSERT_EQ(back.activation_count, 1u);
  EXPECT_EQ(back.activations[0].name, "avoid_collision");
  EXPECT_EQ(back.activations[0].bound_object, "wall");
  // A teammate in the goal mouth: turn to it (left), walking back while the turn would press
  // the ball into the wall.
  const Decision turn = walls->decide(world(corner, true, Pose2{1.0, 0.0, 0}));
  EXPECT_EQ(turn.activations[0].bound_object, "nearest_teammate");
  EXPECT_NEAR(turn.forward, -0.5, 1e-12);
  EXPECT_NEAR(turn.turn, 1.0, 1e-12);
  EXPECT_EQ(turn.action, Action::kNone);
  // wall_pass: false: at a wall it only backs off, teammate or not.
  const auto back_only = make("  - parallel: [{behavior: get_ball}]\n",
                              "avoid_collision: {enabled: true, wall_clearance_m: 0.05, "
                              "wall_back: 0.5, wall_pass: false}\n");
  const Decision off = back_only->decide(world(corner, true, Pose2{1.0, 0.0, 0}));
  expect_command(off, -0.5, 0, 0);
  EXPECT_EQ(off.activations[0].bound_object, "wall");
  // Walking along the sideline (facing +x, the ball 0.04 m off it) is no collision; nor is
  // facing the goal mouth: that wall is the goal.
  expect_command(walls->decide(world({0.0, -0.69, 0}, true, std::nullopt)), 1, 0, 0);
  expect_command(walls->decide(world({0.78, 0.1, 0}, true, std::nullopt)), 1, 0, 0);
  // Beside the post (the ball at y = 0.26, 0.02 m off the end wall) it is a wall again.
  expect_command(walls->decide(world({0.785, 0.26, 0}, true, std::nullopt)), -0.5, 0, 0);
  // Facing the wall but already walking back (`parallel`, its teammate far behind): nothing
  // to stop.
  const auto backing = make("  - parallel: [{behavior: parallel}]\n",
                            "avoid_collision: {enabled: true, wall_clearance_m: 0.05}\n");
  expect_command(backing->decide(world(corner, true, Pose2{-0.5, -0.5, 0})), -1, 0, 0);
}

TEST(Bindings, EnemyGoalOpenSideIsTheMiddleOfTheWiderGapTheKeeperLeaves) {
  // Blue attacks the goal at (1, 0); its mouth is |y| < 0.25.
  ASSERT_EQ(parse_binding("enemy_goal_open_side"), ObjectBinding::kEnemyGoalOpenSide);
  EXPECT_EQ(binding_name(ObjectBinding::kEnemyGoalOpenSide), "enemy_goal_open_side");
  const Pose2 me{0.4, 0.1, 0};
  const auto open_side = [&](std::optional<Vec2> opponent) {
    WorldBuilder w(me);
    if (opponent) w.opponent(*opponent);
    const auto where = resolve(ObjectBinding::kEnemyGoalOpenSide, w.build());
    EXPECT_TRUE(where.has_value());
    return where.value_or(Vec2{-9, -9});
  };
  const auto expect_at = [](Vec2 got, Vec2 want) {
    EXPECT_NEAR(got.x, want.x, 1e-6);
    EXPECT_NEAR(got.y, want.y, 1e-6);
  };
  // No keeper, or the only opponent far from the goal: the goal centre, as enemy_goal.
  expect_at(open_side(std::nullopt), {1.0, 0.0});
  expect_at(open_side(Vec2{0.3, -0.5}), {1.0, 0.0});
  // A keeper at y = 0.08: the wider gap is on the -y side, from -0.25 to 0.08.
  expect_at(open_side(Vec2{0.95, 0.08}), {1.0, -0.085});
  // At y = -0.1 the wider gap is on the +y side.
  expect_at(open_side(Vec2{0.9, -0.1}), {1.0, 0.075});
  // A keeper beside the post (off the mouth) counts as at its post: the mouth's middle.
  expect_at(open_side(Vec2{0.9, 0.4}), {1.0, 0.0});
  // 0.5 m from the goal centre is the reach; a robot just beyond it keeps nothing.
  expect_at(open_side(Vec2{0.5, 0.1}), {1.0, 0.0});
  expect_at(open_side(Vec2{0.55, 0.1}), {1.0, -0.075});
  // Of two opponents near the goal, the nearer its centre keeps it (whichever is listed first).
  for (const bool keeper_first : {true, false}) {
    WorldBuilder w(me);
    const Vec2 keeper{0.9, -0.1}, other{0.7, 0.2};
    w.opponent(keeper_first ? keeper : other).opponent(keeper_first ? other : keeper);
    const auto where = resolve(ObjectBinding::kEnemyGoalOpenSide, w.build());
    ASSERT_TRUE(where.has_value());
    expect_at(*where, {1.0, 0.075});
  }
  // The same for the yellow team, whose enemy goal is at (-1, 0).
  world_model::WorldModel yellow("r3", Team::kYellow, FieldModel::standard(), {});
  const Pose2 at{-0.5, 0, kPi};
  const Polar keeper = polar_from(at, {-0.95, -0.05});
  yellow.update_self(
      10.0, at, 0.01, false,
      {world_model::ObjectSighting{false, Team::kBlue, keeper.bearing, keeper.range}});
  const auto where = resolve(ObjectBinding::kEnemyGoalOpenSide, yellow);
  ASSERT_TRUE(where.has_value());
  expect_at(*where, {-1.0, 0.1});
}

TEST_F(ArbiterTest, LearntBehaviorControllerIsAOneMemberParallelSet) {
  std::string solo_text =
      "controller: learnt_behavior\n"
      "behavior: {name: get_object, casebase: {toward}, bind: {object: ball}}\n";
  solo_text = fill(solo_text, "toward", paths_.at("toward"));
  const auto solo = make_controller(ConfigNode::from_string(solo_text, "solo.yaml"));
  EXPECT_STREQ(solo->name(), "learnt_behavior");
  const auto arbiter =
      make("  - parallel: [{behavior: get_ball}]\n", "avoid_collision: {enabled: true}\n");
  for (const auto& world : {WorldBuilder().ball({0.5, 0.3}).build(), WorldBuilder().build(),
                            WorldBuilder().ball({0.8, 0}).opponent({0.25, 0}).build()}) {
    const Decision a = solo->decide(world);
    const Decision b = arbiter->decide(world);
    EXPECT_EQ(a.forward, b.forward);
    EXPECT_EQ(a.strafe, b.strafe);
    EXPECT_EQ(a.turn, b.turn);
    EXPECT_EQ(a.action, b.action);
    ASSERT_EQ(a.activation_count, b.activation_count);
    for (std::size_t i = 0; i < a.activation_count; ++i) {
      EXPECT_EQ(a.activations[i].name, b.activations[i].name);
      EXPECT_EQ(a.activations[i].bound_object, b.activations[i].bound_object);
      EXPECT_EQ(a.activations[i].weight, b.activations[i].weight);
      EXPECT_EQ(a.activations[i].case_id, b.activations[i].case_id);
    }
  }
}

TEST_F(ArbiterTest, DecideNeitherThrowsNorAllocates) {
  const auto arbiter = make(
      "  - parallel:\n"
      "      - {behavior: parallel, when: \"not has_ball and not closest_to_ball\"}\n"
      "      - {behavior: get_ball, when: \"not has_ball and closest_to_ball\"}\n"
      "      - {behavior: sideline, when: \"has_ball and not goal_within(1.0)\"}\n"
      "      - {behavior: get_goal, when: \"has_ball and goal_within(1.0)\"}\n"
      "  - sequence: [{behavior: get_ball, until: has_ball}, {behavior: shoot}]\n"
      "  - override: {behavior: avoid, when: \"obstacle_ahead(0.5) or enemy_has_ball\"}\n",
      "avoid_collision: {enabled: true}\n");
  static_assert(noexcept(
      std::declval<const Arbiter&>().decide(std::declval<const world_model::WorldModel&>())));
  const std::vector<world_model::WorldModel> worlds{
      WorldBuilder().ball({0.5, 0}).teammate("r2", {0.2, 0.5, 0}).build(),
      WorldBuilder().holding_ball().teammate("r2", {0.2, 0.5, 0}).opponent({0.4, 0.1}).build(),
      WorldBuilder({0.5, 0, 0}).holding_ball().build(),
      WorldBuilder().ball({0.5, 0}).opponent({0.6, 0}).opponent({0.2, 0}).build(),
  };
  double sink = 0;
  const long before = test::allocation_count();
  for (int i = 0; i < 400; ++i) {
    sink += arbiter->decide(worlds[i % worlds.size()]).turn;
    if (i % 100 == 99) arbiter->reset();
  }
  EXPECT_EQ(test::allocation_count() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace tacit::arbiter
