// Trigger conditions: the expression language and every atom, on hand-built world models.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "arbiter_fixtures.hpp"
#include "tacit/arbiter/conditions.hpp"

namespace tacit::arbiter {
namespace {

using test::WorldBuilder;

bool eval(const std::string& text, const world_model::WorldModel& world,
          double moving_direction_rad = 0) {
  return Condition::parse(text).evaluate(ConditionContext{world, moving_direction_rad});
}

// The ConditionError parse() throws for `text`.
ConditionError parse_error(const std::string& text) {
  try {
    Condition::parse(text);
  } catch (const ConditionError& e) {
    return e;
  }
  ADD_FAILURE() << "'" << text << "' parsed";
  return ConditionError(0, "");
}

TEST(Conditions, AndBindsTighterThanOrAndNotTighterStill) {
  const auto w = WorldBuilder().build();
  EXPECT_TRUE(eval("true", w));
  EXPECT_FALSE(eval("false", w));
  EXPECT_TRUE(eval("true or false and false", w));
  EXPECT_FALSE(eval("(true or false) and false", w));
  EXPECT_TRUE(eval("not false and true", w));
  EXPECT_FALSE(eval("not (false or true)", w));
  EXPECT_TRUE(eval("not not true", w));
  EXPECT_TRUE(eval("  ( ( true ) )  ", w));
  EXPECT_EQ(Condition::parse("has_ball or false").text(), "has_ball or false");
}

TEST(Conditions, BallAtoms) {
  const auto nothing = WorldBuilder().build();
  EXPECT_FALSE(eval("ball_known", nothing));
  EXPECT_FALSE(eval("has_ball", nothing));
  EXPECT_FALSE(eval("closest_to_ball", nothing));  // no ball, nobody is closest

  const auto held = WorldBuilder().holding_ball().build();
  EXPECT_TRUE(eval("has_ball and ball_known", held));

  const auto seen = WorldBuilder().ball({0.5, 0}).build();
  EXPECT_TRUE(eval("ball_known and not has_ball and closest_to_ball", seen));

  const auto mate_nearer = WorldBuilder().ball({0.5, 0}).teammate("r2", {0.6, 0, 0}).build();
  EXPECT_FALSE(eval("closest_to_ball", mate_nearer));
  const auto mate_farther = WorldBuilder().ball({0.5, 0}).teammate("r2", {-0.6, 0, 0}).build();
  EXPECT_TRUE(eval("closest_to_ball", mate_farther));

  EXPECT_FALSE(eval("teammate_has_ball", mate_farther));
  const auto mate_holds = WorldBuilder().teammate("r2", {-0.6, 0, 0}, true).build();
  EXPECT_TRUE(eval("teammate_has_ball", mate_holds));
}

TEST(Conditions, EnemyHasBallWhenAnOpponentIsAtTheBallAndNoneOfUsHoldsIt) {
  EXPECT_TRUE(eval("enemy_has_ball", WorldBuilder().ball({0.5, 0}).opponent({0.6, 0}).build()));
  EXPECT_FALSE(eval("enemy_has_ball", WorldBuilder().ball({0.5, 0}).opponent({0.9, 0}).build()));
  EXPECT_TRUE(
      eval("enemy_has_ball(0.5)", WorldBuilder().ball({0.5, 0}).opponent({0.9, 0}).build()));
  EXPECT_FALSE(eval("enemy_has_ball", WorldBuilder().opponent({0.6, 0}).build()));  // no ball
  // Ours: the opponent only stands next to it.
  EXPECT_FALSE(eval("enemy_has_ball", WorldBuilder().holding_ball().opponent({0.3, 0}).build()));
  EXPECT_FALSE(eval(
      "enemy_has_ball",
      WorldBuilder().ball({0.5, 0}).opponent({0.6, 0}).teammate("r2", {0.4, 0, 0}, true).build()));
}

TEST(Conditions, ContestingBallIsClosestToABallAnOpponentIsAtWithinTheArbitersRadius) {
  const auto contesting = [](const world_model::WorldModel& world, double radius_m) {
    return Condition::parse("contesting_ball")
        .evaluate(ConditionContext{world, 0.0, BallContest{radius_m}});
  };
  const auto at_ball = WorldBuilder().ball({0.5, 0}).opponent({0.75, 0}).build();
  EXPECT_TRUE(contesting(at_ball, 0.3));
  EXPECT_FALSE(contesting(at_ball, 0.2));  // 0.25 m from the ball: not at it
  EXPECT_FALSE(contesting(at_ball, 0.0));  // no contest configured
  // The same as "closest_to_ball and enemy_has_ball(radius)", which test 2 wrote before.
  const std::vector<world_model::WorldModel> worlds{
      at_ball,
      WorldBuilder().ball({0.5, 0}).opponent({0.75, 0}).teammate("r2", {0.6, 0.1, 0}).build(),
      WorldBuilder().ball({0.5, 0}).opponent({0.75, 0}).teammate("r2", {0.6, 0, 0}, true).build(),
      WorldBuilder().holding_ball().opponent({0.3, 0}).build(),
      WorldBuilder().opponent({0.3, 0}).build(),
      WorldBuilder().ball({0.5, 0}).opponent({1.0, 0.5}).opponent({0.6, -0.1}).build(),
  };
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    EXPECT_EQ(contesting(worlds[i], 0.3),
              eval("closest_to_ball and enemy_has_ball(0.3)", worlds[i]))
        << "world " << i;
  }
  EXPECT_FALSE(contesting(worlds[1], 0.3));  // the teammate is nearer the ball
}

// The world model's ball velocity comes from the robot's own successive sightings; ball_coming
// holds while the ball rolls at the robot.
TEST(Conditions, BallComingWhenTheBallRollsAtTheRobot) {
  const Pose2 me{0, 0, 0};
  auto rolling = [&](Vec2 first, Vec2 second, double dt, bool holding = false) {
    world_model::WorldModel w("r1", Team::kBlue, FieldModel::standard(), {});
    auto seen = [&](Vec2 at) {
      const Polar p = polar_from(me, at);
      return std::vector<world_model::ObjectSighting>{{true, Team::kBlue, p.bearing, p.range}};
    };
    w.update_self(10.0, me, 0.01, false, seen(first));
    w.expire(10.0);
    w.update_self(10.0 + dt, me, 0.01, holding, seen(second));
    w.expire(10.0 + dt);
    return w;
  };
  // 0.8 m ahead, rolling back at 1 m/s (smoothed from rest: 0.5 m/s estimated).
  const auto at_me = rolling({0.9, 0.05}, {0.8, 0.05}, 0.1);
  EXPECT_NEAR(at_me.ball()->velocity.x, -0.5, 1e-6);
  EXPECT_TRUE(eval("ball_coming", at_me));
  EXPECT_TRUE(eval("ball_coming(0.4)", at_me));
  EXPECT_FALSE(eval("ball_coming(0.6)", at_me));
  EXPECT_FALSE(eval("ball_coming", rolling({0.8, 0}, {0.9, 0}, 0.1)));      // rolling away
  EXPECT_FALSE(eval("ball_coming", rolling({0.8, 0.5}, {0.7, 0.5}, 0.1)));  // passes 0.5 m off
  EXPECT_FALSE(eval("ball_coming", rolling({0.82, 0}, {0.8, 0}, 0.1)));     // 0.1 m/s: rolling out
  EXPECT_FALSE(
      eval("ball_coming", rolling({0.9, 0.05}, {0.8, 0.05}, 1.0)));  // sightings too far apart
  EXPECT_FALSE(eval("ball_coming", rolling({0.9, 0}, {0.8, 0}, 0.1, true)));  // now held
  EXPECT_EQ(rolling({0.9, 0}, {0.8, 0}, 0.1, true).ball()->velocity.norm(), 0.0);
  EXPECT_NE(std::string(parse_error("ball_coming(0)").what()).find("(0, 5] m/s"),
            std::string::npos);
}

TEST(Conditions, ObstacleAheadLooksAlongTheMovingDirection) {
  const auto w = WorldBuilder().opponent({0.4, 0}).build();  // 40 cm straight ahead
  EXPECT_TRUE(eval("obstacle_ahead(0.5)", w, 0.0));
  EXPECT_FALSE(eval("obstacle_ahead(0.3)", w, 0.0));          // too far
  EXPECT_FALSE(eval("obstacle_ahead(0.5)", w, kPi / 2));      // strafing left: not in the way
  EXPECT_TRUE(eval("obstacle_ahead(0.5, 1.6)", w, kPi / 2));  // ...unless the cone is wide

  const auto left = WorldBuilder().teammate("r2", {0, 0.3, 0}).build();  // teammates count too
  EXPECT_FALSE(eval("obstacle_ahead(0.5)", left, 0.0));
  EXPECT_TRUE(eval("obstacle_ahead(0.5)", left, kPi / 2));

  // The robot's heading matters: facing +y, the opponent at +x is on its right.
  const auto turned = WorldBuilder({0, 0, kPi / 2}).opponent({0.4, 0}).build();
  EXPECT_FALSE(eval("obstacle_ahead(0.5)", turned, 0.0));
  EXPECT_TRUE(eval("obstacle_ahead(0.5)", turned, -kPi / 2));
}

TEST(Conditions, MovingDirectionOfACommand) {
  EXPECT_DOUBLE_EQ(moving_direction_rad(0, 0), 0.0);        // not moving: straight ahead
  EXPECT_DOUBLE_EQ(moving_direction_rad(0.02, 0.02), 0.0);  // dead-zone residue
  EXPECT_DOUBLE_EQ(moving_direction_rad(0, 1), kPi / 2);
  EXPECT_DOUBLE_EQ(moving_direction_rad(-1, 0), kPi);
}

TEST(Conditions, Distances) {
  // Blue attacks +x: the enemy goal is at (1, 0).
  const auto near_goal = WorldBuilder({0.3, 0, 0}).ball({0.5, 0.2}).build();
  EXPECT_TRUE(eval("goal_within(1.0)", near_goal));
  EXPECT_FALSE(eval("goal_within(0.5)", near_goal));
  EXPECT_TRUE(eval("distance_below(ball, 0.3)", near_goal));
  EXPECT_FALSE(eval("distance_below(ball, 0.25)", near_goal));
  EXPECT_TRUE(eval("distance_below(own_goal, 1.5)", near_goal));
  EXPECT_FALSE(eval("distance_below(own_goal, 1.2)", near_goal));
  // Unknown objects are never near.
  EXPECT_FALSE(eval("distance_below(nearest_teammate, 5)", near_goal));
  EXPECT_FALSE(eval("distance_below(nearest_opponent, 5)", near_goal));
  const auto crowded = WorldBuilder().opponent({0.5, 0}).teammate("r2", {0, 0.4, 0}).build();
  EXPECT_TRUE(eval("distance_below(nearest_robot, 0.45)", crowded));  // the teammate
  EXPECT_TRUE(eval("distance_below(nearest_opponent, 0.55)", crowded));
  EXPECT_FALSE(eval("distance_below(nearest_opponent, 0.45)", crowded));
}

TEST(Conditions, SyntaxErrorsSayWhatAndWhere) {
  EXPECT_STREQ(parse_error("hass_ball").what(),
               ("column 1: unknown condition 'hass_ball' (expected " + condition_atom_names() + ")")
                   .c_str());
  EXPECT_EQ(parse_error("has_ball and").column(), 13u);
  EXPECT_STREQ(parse_error("has_ball && ball_known").what(),
               "column 10: unexpected '&': write 'and', 'or', 'not'");
  EXPECT_STREQ(parse_error("(has_ball or ball_known").what(), "column 1: '(' is never closed");
  EXPECT_STREQ(parse_error("has_ball ball_known").what(),
               "column 10: expected 'and', 'or' or the end, found 'ball_known'");
  EXPECT_STREQ(parse_error("").what(), "column 1: empty condition");
  EXPECT_STREQ(parse_error("and has_ball").what(),
               "column 1: expected a condition (or 'not', '('), found 'and'");
  EXPECT_STREQ(parse_error("obstacle_ahead").what(),
               "column 1: obstacle_ahead takes a distance in metres and an optional half-angle "
               "in radians");
  EXPECT_STREQ(parse_error("has_ball(1)").what(), "column 1: has_ball takes no arguments");
  EXPECT_STREQ(parse_error("obstacle_ahead(50)").what(),
               "column 16: distance 50 of obstacle_ahead must be in (0, 5] metres");
  EXPECT_STREQ(parse_error("obstacle_ahead(0.5, 4)").what(),
               "column 21: half-angle 4 of obstacle_ahead must be in (0, pi] radians");
  EXPECT_EQ(std::string(parse_error("distance_below(goalie, 1)").what())
                .rfind("column 16: unknown object 'goalie' (expected ball, ", 0),
            0u);
  EXPECT_STREQ(parse_error("goal_within(1.0.0)").what(), "column 13: not a number: '1.0.0'");
  EXPECT_STREQ(parse_error("goal_within(1.0").what(),
               "column 16: expected ',' or ')' in the arguments of 'goal_within'");
}

TEST(Conditions, NestingIsBoundedByTheFixedEvaluationStack) {
  // "true or (true or (... false))": each level keeps one value on the stack.
  auto nested = [](std::size_t levels) {
    std::string s = "false";
    for (std::size_t i = 1; i < levels; ++i) s = "true and (" + s + ")";
    return s;
  };
  const auto w = WorldBuilder().build();
  EXPECT_FALSE(eval(nested(Condition::kMaxDepth), w));
  EXPECT_STREQ(parse_error(nested(Condition::kMaxDepth + 1)).what(),
               "column 1: nested more than 32 deep");
}

// Found by review for fuzzing (fuzz_condition): the parser recursed once per 'not' or '('
// before any depth check, so a long enough condition overflowed the stack.
TEST(Conditions, DeepNotsAndParenthesesAreAnErrorNotAStackOverflow) {
  std::string parens(200000, '(');
  EXPECT_STREQ(parse_error(parens + "true").what(),
               "column 65: nested more than 64 deep ('not' and '(')");
  std::string nots;
  for (int i = 0; i < 100000; ++i) nots += "not ";
  EXPECT_STREQ(parse_error(nots + "true").what(),
               "column 257: nested more than 64 deep ('not' and '(')");
  const auto w = WorldBuilder().build();
  std::string fine;
  for (int i = 0; i < 63; ++i) fine += "not ";
  EXPECT_TRUE(eval(fine + "false", w));  // 63 nots of false
}

}  // namespace
}  // namespace tacit::arbiter
