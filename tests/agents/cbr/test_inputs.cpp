// Table I input instances from SI situations, in the paper's units.

#include <gtest/gtest.h>

#include <numbers>

#include "tacit/cbr/behavior.hpp"
#include "tacit/units.hpp"

namespace tacit::cbr {
namespace {

using units::deg_to_rad;

TEST(BehaviorNames, RoundTripAndUnknown) {
  for (Behavior b : kAllBehaviors) EXPECT_EQ(parse_behavior(behavior_name(b)), b);
  EXPECT_FALSE(parse_behavior("avoid_collision").has_value());  // analytical, not learnt
  EXPECT_FALSE(parse_behavior("GetObject").has_value());
}

TEST(InputSpecs, TableOne) {
  const auto names = [](Behavior b) {
    std::vector<std::string> out;
    for (const auto& s : input_specs(b)) out.emplace_back(s.name);
    return out;
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(names(Behavior::kGetObject), (V{"O_rho", "O_theta"}));
  EXPECT_EQ(names(Behavior::kAvoidObject), (V{"O_rho", "O_theta"}));
  EXPECT_EQ(names(Behavior::kGoSideline), (V{"theta_ref-R_theta", "R_Y"}));
  EXPECT_EQ(names(Behavior::kMoveInParallel), (V{"theta_ref-R_theta", "O2_X-R_X", "O2_Y-R_Y"}));
  EXPECT_EQ(names(Behavior::kDefendObject), (V{"O1_X-R_X", "O1_Y-R_Y", "O2_X-R_X", "O2_Y-R_Y"}));
  // Angles (and only angles) are in degrees and marked to wrap.
  for (Behavior b : kAllBehaviors) {
    for (const auto& s : input_specs(b)) {
      EXPECT_EQ(s.angle, s.unit == "deg") << s.name;
      EXPECT_TRUE(s.unit == "deg" || s.unit == "cm") << s.name;
    }
  }
}

TEST(WrapDeg, HalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_deg(0), 0);
  EXPECT_DOUBLE_EQ(wrap_deg(180), -180);
  EXPECT_DOUBLE_EQ(wrap_deg(-180), -180);
  EXPECT_DOUBLE_EQ(wrap_deg(350), -10);
  EXPECT_DOUBLE_EQ(wrap_deg(-190), 170);
  EXPECT_DOUBLE_EQ(wrap_deg(725), 5);
  EXPECT_LT(wrap_deg(std::nextafter(180.0, 0.0)), 180.0);
  EXPECT_LT(wrap_deg(-1e-15), 180.0);
}

TEST(ComputeInputs, GetObjectPolarRelativeToHeading) {
  // Ball 1 m straight ahead.
  InputVector in = compute_inputs(Behavior::kGetObject, {.robot = {0, 0, 0}, .object1 = {1, 0}});
  ASSERT_EQ(in.size, 2u);
  EXPECT_NEAR(in[0], 100.0, 1e-9);
  EXPECT_NEAR(in[1], 0.0, 1e-9);
  // Robot facing +y: a ball on +x is 90 deg to its right (negative, counter-clockwise +).
  in = compute_inputs(Behavior::kGetObject, {.robot = {0, 0, kPi / 2}, .object1 = {1, 0}});
  EXPECT_NEAR(in[0], 100.0, 1e-9);
  EXPECT_NEAR(in[1], -90.0, 1e-9);
  // Robot at (1, 1) facing -x; ball at (0.7, 1.4): 30 cm back, 40 cm up = 50 cm away,
  // bearing atan2(-40, 30) in the robot frame.
  in = compute_inputs(Behavior::kGetObject, {.robot = {1, 1, kPi}, .object1 = {0.7, 1.4}});
  EXPECT_NEAR(in[0], 50.0, 1e-9);
  EXPECT_NEAR(in[1], units::rad_to_deg(std::atan2(-0.4, 0.3)), 1e-9);
  // Wrapping: heading 170 deg, ball in world direction -170 deg: 20 deg to the left.
  const Vec2 ball{std::cos(deg_to_rad(-170)), std::sin(deg_to_rad(-170))};
  in = compute_inputs(Behavior::kAvoidObject, {.robot = {0, 0, deg_to_rad(170)}, .object1 = ball});
  EXPECT_NEAR(in[0], 100.0, 1e-9);
  EXPECT_NEAR(in[1], 20.0, 1e-9);
}

TEST(ComputeInputs, GoSideline) {
  // Moving right (theta_ref 0) while facing -y: turn +90 deg; 40 cm above the centre line.
  InputVector in =
      compute_inputs(Behavior::kGoSideline, {.robot = {0.3, 0.4, -kPi / 2}, .theta_ref_rad = 0});
  ASSERT_EQ(in.size, 2u);
  EXPECT_NEAR(in[0], 90.0, 1e-9);
  EXPECT_NEAR(in[1], 40.0, 1e-9);
  // Moving left (pi) while facing -170 deg: 350 deg wraps to -10.
  in = compute_inputs(Behavior::kGoSideline,
                      {.robot = {0, -0.55, deg_to_rad(-170)}, .theta_ref_rad = kPi});
  EXPECT_NEAR(in[0], -10.0, 1e-9);
  EXPECT_NEAR(in[1], -55.0, 1e-9);
}

TEST(ComputeInputs, MoveInParallelUsesObject2) {
  const InputVector in =
      compute_inputs(Behavior::kMoveInParallel, {.robot = {0.2, -0.1, deg_to_rad(30)},
                                                 .object1 = {9, 9},  // unused
                                                 .object2 = {0.5, 0.6},
                                                 .theta_ref_rad = 0});
  ASSERT_EQ(in.size, 3u);
  EXPECT_NEAR(in[0], -30.0, 1e-9);
  EXPECT_NEAR(in[1], 30.0, 1e-9);  // field frame, not robot frame
  EXPECT_NEAR(in[2], 70.0, 1e-9);
}

TEST(ComputeInputs, DefendObjectRobotFrameDifferences) {
  // Facing +y (90 deg): robot-frame x is field +y, robot-frame y is field -x.
  const InputVector in =
      compute_inputs(Behavior::kDefendObject, {.robot = {-0.5, 0.25, std::numbers::pi / 2},
                                               .object1 = {-1.0, 0.0},
                                               .object2 = {0.1, -0.3}});
  ASSERT_EQ(in.size, 4u);
  EXPECT_NEAR(in[0], -25.0, 1e-9);  // the goal is behind
  EXPECT_NEAR(in[1], 50.0, 1e-9);   // ...and to the left
  EXPECT_NEAR(in[2], -55.0, 1e-9);
  EXPECT_NEAR(in[3], -60.0, 1e-9);
  // Turning the robot changes the inputs: no heading is lost.
  const InputVector turned =
      compute_inputs(Behavior::kDefendObject,
                     {.robot = {-0.5, 0.25, 0.0}, .object1 = {-1.0, 0.0}, .object2 = {0.1, -0.3}});
  EXPECT_NEAR(turned[0], -50.0, 1e-9);
  EXPECT_NEAR(turned[1], -25.0, 1e-9);
}

}  // namespace
}  // namespace tacit::cbr
