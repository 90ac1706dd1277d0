#pragma once
// Trigger conditions of the upper layer (sec. III-E): a tiny expression language, parsed
// once at start-up into a postfix program that evaluate() runs without allocating or
// throwing.
//
//   expression := term ('or' term)*
//   term       := factor ('and' factor)*
//   factor     := 'not' factor | '(' expression ')' | atom
//   atom       := name | name '(' argument (',' argument)* ')'
//
// Atoms (distances in metres, angles in radians, as everywhere on the wire):
//   true, false
//   has_ball                     this robot holds the ball
//   closest_to_ball              no known teammate is nearer the believed ball
//   teammate_has_ball            a teammate reports holding the ball
//   enemy_has_ball[(radius)]     an opponent is within radius (0.25) of the ball while neither
//                                this robot nor a teammate holds it
//   contesting_ball              this robot contests the ball with an opponent at it
//                                (ball_contest.hpp: closest_to_ball and enemy_has_ball(r), r the
//                                arbiter-level contest_ball_m, which must then be set)
//   ball_known                   the world model has a ball belief
//   ball_coming[(speed)]         the ball rolls faster than speed (0.3 m/s) towards this robot
//                                (its line passes within 0.35 m), held by no one of the team
//   obstacle_ahead(d[, half_angle])
//                                a robot (teammate or opponent) nearer than d whose bearing is
//                                within half_angle (0.5) of the moving direction: the
//                                direction of the previous command's translation, or straight
//                                ahead when that command was not translating
//   distance_below(object, d)    the bound object (ball, nearest_robot, ...) is known and
//                                nearer than d
//   goal_within(d)               the enemy goal's centre is nearer than d
//
// Example: "has_ball and not (goal_within(1.0) or obstacle_ahead(0.5))".

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tacit/arbiter/ball_contest.hpp"
#include "tacit/arbiter/bindings.hpp"
#include "tacit/world_model/world_model.hpp"

namespace tacit::arbiter {

// A condition that does not parse. what() says what is wrong and where (1-based column).
class ConditionError : public std::runtime_error {
 public:
  ConditionError(std::size_t column, const std::string& problem);
  std::size_t column() const { return column_; }

 private:
  std::size_t column_;
};

// The atoms listed above.
enum class ConditionAtom : std::uint8_t {
  kTrue,
  kFalse,
  kHasBall,
  kClosestToBall,
  kTeammateHasBall,
  kEnemyHasBall,
  kContestingBall,
  kBallKnown,
  kBallComing,
  kObstacleAhead,
  kDistanceBelow,
  kGoalWithin,
};

// What conditions are evaluated against in one control period.
struct ConditionContext {
  const world_model::WorldModel& world;
  double moving_direction_rad = 0;  // robot frame; 0 straight ahead
  BallContest contest{};            // the arbiter's (contesting_ball)
};

// The moving direction of a command (robot frame): where its translation points, or straight
// ahead when it is (almost) not translating.
double moving_direction_rad(double forward, double strafe);

class Condition {
 public:
  // Throws ConditionError.
  static Condition parse(std::string_view text);
  static Condition always() { return parse("true"); }

  bool evaluate(const ConditionContext& context) const noexcept;
  const std::string& text() const { return text_; }
  // Does the condition mention `atom` (a configuration check: contesting_ball needs a radius)?
  bool uses(ConditionAtom atom) const;

  // The evaluation stack is fixed-size; deeper expressions are rejected by parse().
  static constexpr std::size_t kMaxDepth = 32;

 private:
  enum class OpCode : std::uint8_t { kAtom, kNot, kAnd, kOr };
  struct Op {
    OpCode code = OpCode::kAtom;
    ConditionAtom atom = ConditionAtom::kTrue;
    ObjectBinding object = ObjectBinding::kBall;  // distance_below
    double distance_m = 0;                        // radius or distance
    double half_angle_rad = 0;                    // obstacle_ahead
  };
  class Parser;

  static bool evaluate_atom(const Op& op, const ConditionContext& context) noexcept;

  std::string text_;
  std::vector<Op> program_;  // postfix
};

// "true, false, has_ball, ..." for error messages.
std::string condition_atom_names();

}  // namespace tacit::arbiter
