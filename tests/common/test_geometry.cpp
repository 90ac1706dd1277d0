#include <gtest/gtest.h>

#include "tacit/field.hpp"
#include "tacit/geometry.hpp"
#include "tacit/units.hpp"

namespace tacit {
namespace {

TEST(Geometry, WrapAngleStaysInHalfOpenRange) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_NEAR(wrap_angle(3 * kPi), -kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi), -kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi - 0.1), kPi - 0.1, 1e-12);
  for (double a = -20; a < 20; a += 0.37) {
    const double w = wrap_angle(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9);
  }
}

TEST(Geometry, ComposeAndRelativeAreInverse) {
  const Pose2 a{0.3, -0.2, 2.5};
  const Pose2 delta{0.1, 0.05, 1.2};
  const Pose2 b = a.compose(delta);
  const Pose2 back = b.relative_to(a);
  EXPECT_NEAR(back.x, delta.x, 1e-12);
  EXPECT_NEAR(back.y, delta.y, 1e-12);
  EXPECT_NEAR(back.theta, delta.theta, 1e-12);
  EXPECT_NEAR(wrap_angle(b.theta - (a.theta + delta.theta)), 0.0, 1e-12);
}

TEST(Geometry, PolarFromSeesPointsWhereTheyAre) {
  const Pose2 robot{0.0, 0.0, kPi / 2};  // facing +y
  const Polar ahead = polar_from(robot, {0.0, 1.0});
  EXPECT_NEAR(ahead.range, 1.0, 1e-12);
  EXPECT_NEAR(ahead.bearing, 0.0, 1e-12);
  const Polar right = polar_from(robot, {1.0, 0.0});
  EXPECT_NEAR(right.bearing, -kPi / 2, 1e-12);
}

TEST(Units, ConvertBothWays) {
  EXPECT_DOUBLE_EQ(units::m_to_cm(1.25), 125.0);
  EXPECT_DOUBLE_EQ(units::cm_to_m(50.0), 0.5);
  EXPECT_NEAR(units::rad_to_deg(kPi), 180.0, 1e-12);
  EXPECT_NEAR(units::deg_to_rad(90.0), kPi / 2, 1e-12);
}

TEST(Field, StandardFieldMatchesThePaper) {
  const FieldModel f = FieldModel::standard();
  EXPECT_DOUBLE_EQ(f.length_m, 2.0);
  EXPECT_DOUBLE_EQ(f.width_m, 1.5);
  ASSERT_EQ(f.landmarks.size(), 6u);
  for (std::size_t i = 0; i < f.landmarks.size(); ++i) EXPECT_EQ(f.landmarks[i].id, int(i));
  EXPECT_LT(f.own_goal(Team::kBlue).x, 0.0);
  EXPECT_GT(f.enemy_goal(Team::kBlue).x, 0.0);
  EXPECT_TRUE(f.inside({0.99, 0.74}));
  EXPECT_FALSE(f.inside({1.01, 0.0}));
  EXPECT_EQ(parse_team("blue"), Team::kBlue);
  EXPECT_EQ(parse_team("red"), std::nullopt);
}

}  // namespace
}  // namespace tacit
