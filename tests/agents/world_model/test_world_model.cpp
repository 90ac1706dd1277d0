// The world model's memory of opponents: merged sightings, forgetting by age, and forgetting
// by negative evidence (believed where the camera looks, and not seen there).

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tacit/world_model/world_model.hpp"

namespace tacit::world_model {
namespace {

// A sighting of a yellow robot at `at` (field frame) from `me`.
ObjectSighting robot_at(const Pose2& me, Vec2 at) {
  const Polar p = polar_from(me, at);
  return {false, Team::kYellow, p.bearing, p.range};
}

WorldModel blue_model(const WorldModelParams& params = {}) {
  return WorldModel("r1", Team::kBlue, FieldModel::standard(), params);
}

TEST(WorldModelOpponents, AnOpponentInViewThatIsNotSeenThereIsForgotten) {
  auto w = blue_model();
  const Pose2 me{0, 0, 0};
  w.update_self(1.0, me, 0.05, false, {robot_at(me, {1.0, 0.0})}, 0.0);
  ASSERT_EQ(w.opponents().size(), 1u);
  // It has gone: the camera looks at the place (pan 0, 1 m ahead) and sees nothing.
  w.update_self(1.1, me, 0.05, false, {}, 0.0);
  EXPECT_EQ(w.opponents().size(), 1u);  // one miss: the camera may just have missed it
  w.update_self(1.2, me, 0.05, false, {}, 0.0);
  EXPECT_TRUE(w.opponents().empty());
}

TEST(WorldModelOpponents, AMovedOpponentLeavesNoGhostBehind) {
  auto w = blue_model();
  const Pose2 me{0, 0, 0};
  w.update_self(1.0, me, 0.05, false, {robot_at(me, {1.0, 0.0})}, 0.0);
  // Seen again 0.4 m to the side (beyond the merge distance): a second entry at first...
  w.update_self(1.1, me, 0.05, false, {robot_at(me, {1.0, 0.4})}, 0.0);
  w.update_self(1.2, me, 0.05, false, {robot_at(me, {1.0, 0.4})}, 0.0);
  // ...and the old one, in view and not seen twice, is gone long before opponent_forget_s.
  ASSERT_EQ(w.opponents().size(), 1u);
  EXPECT_NEAR(w.opponents()[0].position.y, 0.4, 1e-9);
}

TEST(WorldModelOpponents, OutOfViewTooNearTooFarOrHiddenItIsKept) {
  const Pose2 me{0, 0, 0};
  // The head panned away (the opponent 90 deg off the camera's axis).
  auto a = blue_model();
  a.update_self(1.0, me, 0.05, false, {robot_at(me, {1.0, 0.0})}, 0.0);
  for (int k = 1; k <= 5; ++k) a.update_self(1.0 + 0.1 * k, me, 0.05, false, {}, kPi / 2);
  EXPECT_EQ(a.opponents().size(), 1u);
  // At the view's edge: half of it may be all the image shows.
  auto edge = blue_model();
  const double half_fov = 0.5 * WorldModelParams{}.view_fov_rad;
  const Vec2 at_edge{std::cos(half_fov - 0.05), std::sin(half_fov - 0.05)};
  edge.update_self(1.0, me, 0.05, false, {robot_at(me, at_edge)}, 0.0);
  for (int k = 1; k <= 5; ++k) edge.update_self(1.0 + 0.1 * k, me, 0.05, false, {}, 0.0);
  EXPECT_EQ(edge.opponents().size(), 1u);
  // Too near (its feet below the image) and too far (beyond where robots are told).
  auto near = blue_model(), far = blue_model();
  near.update_self(1.0, me, 0.05, false, {robot_at(me, {0.2, 0.0})}, 0.0);
  far.update_self(1.0, me, 0.05, false, {robot_at(me, {2.5, 0.0})}, 0.0);
  for (int k = 1; k <= 5; ++k) {
    near.update_self(1.0 + 0.1 * k, me, 0.05, false, {}, 0.0);
    far.update_self(1.0 + 0.1 * k, me, 0.05, false, {}, 0.0);
  }
  EXPECT_EQ(near.opponents().size(), 1u);
  EXPECT_EQ(far.opponents().size(), 1u);
  // Behind a teammate the camera sees half way there.
  auto hidden = blue_model();
  hidden.update_self(1.0, me, 0.05, false, {robot_at(me, {1.5, 0.0})}, 0.0);
  const ObjectSighting mate{false, Team::kBlue, 0.02, 0.7};
  for (int k = 1; k <= 5; ++k) hidden.update_self(1.0 + 0.1 * k, me, 0.05, false, {mate}, 0.0);
  EXPECT_EQ(hidden.opponents().size(), 1u);
}

TEST(WorldModelOpponents, SeenAgainItsMissesStartOver) {
  auto w = blue_model();
  const Pose2 me{0, 0, 0};
  for (int k = 0; k < 10; ++k) {
    // Seen every other period (a camera that misses half the time): never forgotten.
    std::vector<ObjectSighting> seen;
    if (k % 2 == 0) seen.push_back(robot_at(me, {1.0, 0.0}));
    w.update_self(1.0 + 0.1 * k, me, 0.05, false, seen, 0.0);
    EXPECT_EQ(w.opponents().size(), 1u) << k;
  }
}

TEST(WorldModelOpponents, WithoutTheViewOnlyAgeForgets) {
  auto w = blue_model();
  const Pose2 me{0, 0, 0};
  w.update_self(1.0, me, 0.05, false, {robot_at(me, {1.0, 0.0})});
  for (int k = 1; k <= 5; ++k) w.update_self(1.0 + 0.1 * k, me, 0.05, false, {});
  EXPECT_EQ(w.opponents().size(), 1u);
  w.expire(1.0 + WorldModelParams{}.opponent_forget_s + 0.01);
  EXPECT_TRUE(w.opponents().empty());
  // opponent_misses 0: no negative evidence either.
  WorldModelParams off;
  off.opponent_misses = 0;
  auto v = blue_model(off);
  v.update_self(1.0, me, 0.05, false, {robot_at(me, {1.0, 0.0})}, 0.0);
  for (int k = 1; k <= 5; ++k) v.update_self(1.0 + 0.1 * k, me, 0.05, false, {}, 0.0);
  EXPECT_EQ(v.opponents().size(), 1u);
}

}  // namespace
}  // namespace tacit::world_model
