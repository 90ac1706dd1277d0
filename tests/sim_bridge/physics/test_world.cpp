// Behaviour of the Box2D field: holding, kicking, referee, determinism, bias, walls, sensing.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tacit/field.hpp"
#include "tacit/geometry.hpp"
#include "tacit/sim/world.hpp"
#include "tacit/units.hpp"

namespace tacit::sim {
namespace {

RobotNoise no_noise() {
  RobotNoise n;
  n.velocity_fraction = 0;
  n.odometry_fraction = 0;
  n.range_fraction = 0;
  n.bearing_rad = 0;
  n.detection_probability = 1.0;
  n.speed_scale = 1.0;
  n.turn_bias_rad_per_m = 0;
  return n;
}

// n robots, noise-free, blue attacking; robot i starts in a row in the blue half.
Scenario make_scenario(int n) {
  Scenario s;
  s.name = "unit";
  s.episode_timeout_s = 1000;
  s.ball_start = {-0.05, 0.05, -0.05, 0.05, 0, 0};
  for (int i = 0; i < n; ++i) {
    RobotSpec r;
    r.id = "r" + std::to_string(i + 1);
    r.team = i < 2 ? Team::kBlue : Team::kYellow;
    r.config = "/dev/null";
    const double y = -0.5 + 0.4 * i;
    r.start = {-0.8, -0.4, y - 0.05, y + 0.05, -0.5, 0.5};
    r.noise = no_noise();
    s.robots.push_back(r);
  }
  return s;
}

// Ball centre where a robot at `p` holds it.
Vec2 mouth(const World& w, const Pose2& p) {
  return p.to_world({0.5 * w.scenario().robots[0].length_m + 0.045, 0.0});
}

void run(World& w, int ticks) {
  for (int k = 0; k < ticks; ++k) w.tick();
}

// One robot at `p` holding the ball after one tick.
void place_holding(World& w, const Pose2& p) {
  w.place({p}, mouth(w, p));
  w.tick();
  ASSERT_EQ(w.ball_holder(), 0);
}

TEST(World, FreeBallInTheMouthIsTaken) {
  World w(FieldModel::standard(), make_scenario(1));
  const Pose2 p{-0.5, 0.2, 0.3};
  w.place({p}, p.to_world({0.2, 0.01}));
  EXPECT_EQ(w.ball_holder(), -1);
  w.tick();
  EXPECT_EQ(w.ball_holder(), 0);
  EXPECT_TRUE(w.sense(0).holding_ball);
}

TEST(World, BallBesideTheRobotIsNotTaken) {
  World w(FieldModel::standard(), make_scenario(1));
  const Pose2 p{-0.5, 0.2, 0.0};
  w.place({p}, p.to_world({0.0, 0.2}));
  run(w, 5);
  EXPECT_EQ(w.ball_holder(), -1);
}

TEST(World, HeldBallFollowsTheRobot) {
  World w(FieldModel::standard(), make_scenario(1));
  place_holding(w, {-0.8, -0.3, 0.0});
  const Pose2 start = w.robot_pose(0);
  w.set_command(0, {1.0, 0.0, 0.2, Action::kNone});
  for (int k = 0; k < 30; ++k) {
    w.tick();
    ASSERT_EQ(w.ball_holder(), 0) << "tick " << k;
    const Pose2 p = w.robot_pose(0);
    EXPECT_LT((w.ball_position() - mouth(w, p)).norm(), 0.03) << "tick " << k;
  }
  EXPECT_GT((w.robot_pose(0).position() - start.position()).norm(), 0.6);
}

// Stale commands: halt stands a walking robot still within the tick; a zero command only
// slows its gait down.
TEST(World, HaltStandsTheRobotStillAtOnceAZeroCommandSlowsDown) {
  for (const bool halt : {true, false}) {
    World w(FieldModel::standard(), make_scenario(1));
    w.place({{-0.5, 0.0, 0.0}}, {0.8, 0.6});
    w.set_command(0, {1.0, 0.0, 0.0, Action::kNone});
    run(w, 10);
    if (halt) {
      w.halt(0);
    } else {
      w.set_command(0, {});
    }
    const Pose2 before = w.robot_pose(0);
    w.tick();
    const double moved = (w.robot_pose(0).position() - before.position()).norm();
    if (halt) {
      EXPECT_LT(moved, 1e-4);
    } else {
      EXPECT_GT(moved, 0.005);
    }
  }
}

TEST(World, KickReleasesAndMovesTheBall) {
  World w(FieldModel::standard(), make_scenario(1));
  place_holding(w, {-0.8, 0.3, 0.0});
  const Vec2 before = w.ball_position();
  w.set_command(0, {0.0, 0.0, 0.0, Action::kKick});
  w.tick();
  EXPECT_EQ(w.ball_holder(), -1);
  EXPECT_FALSE(w.sense(0).holding_ball);
  EXPECT_GT(w.ball_velocity().x, 1.0);
  run(w, 60);  // rolls out on friction
  const double travelled = (w.ball_position() - before).norm();
  EXPECT_GT(travelled, 1.0);
  EXPECT_LT(travelled, 1.5);
  EXPECT_LT(w.ball_velocity().norm(), 0.05);
  EXPECT_EQ(w.outcome(), EpisodeOutcome::kRunning);
}

TEST(World, PassIsSlowerThanKick) {
  World w(FieldModel::standard(), make_scenario(1));
  place_holding(w, {-0.8, 0.3, 0.0});
  const Vec2 before = w.ball_position();
  w.set_command(0, {0.0, 0.0, 0.0, Action::kPass});
  w.tick();
  EXPECT_EQ(w.ball_holder(), -1);
  run(w, 60);
  const double travelled = (w.ball_position() - before).norm();
  EXPECT_GT(travelled, 0.6);
  EXPECT_LT(travelled, 1.1);
}

TEST(World, KickerCannotRegrabAtOnceButCanLater) {
  Scenario s = make_scenario(1);
  s.ball_kick_speed_mps = 0.0;  // the ball stays in the mouth after the kick
  World w(FieldModel::standard(), s);
  place_holding(w, {-0.5, 0.3, 0.0});
  w.set_command(0, {0.0, 0.0, 0.0, Action::kKick});
  w.tick();
  EXPECT_EQ(w.ball_holder(), -1);
  w.set_command(0, {0.0, 0.0, 0.0, Action::kNone});
  run(w, 3);  // 0.4 s after the kick
  EXPECT_EQ(w.ball_holder(), -1);
  run(w, 2);  // 0.6 s
  EXPECT_EQ(w.ball_holder(), 0);
}

TEST(World, KickWithoutBallDoesNothing) {
  World w(FieldModel::standard(), make_scenario(1));
  w.place({{-0.5, 0.3, 0.0}}, {0.3, -0.3});
  w.set_command(0, {0.0, 0.0, 0.0, Action::kKick});
  w.tick();
  EXPECT_LT(w.ball_velocity().norm(), 1e-6);
}

TEST(World, HeldBallIsNotStolen) {
  World w(FieldModel::standard(), make_scenario(2));
  const Pose2 holder{-0.3, 0.0, 0.0};
  const Pose2 thief{0.14, 0.0, kPi};  // nose towards the held ball
  w.place({holder, thief}, mouth(w, holder));
  w.tick();
  ASSERT_EQ(w.ball_holder(), 0);
  w.set_command(1, {1.0, 0.0, 0.0, Action::kNone});
  run(w, 20);
  EXPECT_EQ(w.ball_holder(), 0);
}

// An ERS-7 holds the ball under its chin: a robot walking into it from the side or at a slant
// pushes the holder, ball and all, and never knocks the ball loose (a defender that could
// would take the ball from every attacker it reaches).
TEST(World, HeldBallIsNotKnockedLooseFromTheSideOrAtASlant) {
  for (const double approach_deg : {90.0, 60.0, 30.0, -30.0, -60.0, -90.0}) {
    World w(FieldModel::standard(), make_scenario(2));
    const Pose2 holder{-0.3, 0.0, 0.0};
    const Vec2 ball = mouth(w, holder);
    // The thief starts 0.3 m from the ball on the bearing approach_deg and walks at it.
    const double a = approach_deg * kPi / 180.0;
    const Pose2 thief{ball.x + 0.3 * std::cos(a), ball.y + 0.3 * std::sin(a), wrap_angle(a + kPi)};
    w.place({holder, thief}, ball);
    w.tick();
    ASSERT_EQ(w.ball_holder(), 0) << approach_deg;
    w.set_command(0, {0.3, 0.0, 0.0, Action::kNone});  // the holder keeps walking slowly
    for (int k = 0; k < 30; ++k) {
      w.set_command(1, {1.0, 0.0, 0.0, Action::kNone});
      w.tick();
      ASSERT_EQ(w.ball_holder(), 0) << "approach " << approach_deg << " deg, tick " << k;
      EXPECT_LT((w.ball_position() - mouth(w, w.robot_pose(0))).norm(), 0.01)
          << "approach " << approach_deg << " deg, tick " << k;
    }
    // The thief did reach the ball: it pushed the holder off its straight line.
    EXPECT_GT(std::abs(w.robot_pose(0).y) + std::abs(w.robot_pose(0).theta), 0.02) << approach_deg;
  }
}

// Only a kick or a pass lets go: a held ball goes where the holder goes, into the goal too.
TEST(World, HeldBallMovesWithItsHolderAndIsReportedThere) {
  World w(FieldModel::standard(), make_scenario(1));
  place_holding(w, {0.0, 0.0, 0.0});
  w.set_command(0, {1.0, 0.5, 0.5, Action::kNone});
  run(w, 10);
  ASSERT_EQ(w.ball_holder(), 0);
  const Pose2 p = w.robot_pose(0);
  EXPECT_LT((w.ball_position() - mouth(w, p)).norm(), 0.01);
  EXPECT_GT(w.ball_velocity().norm(), 0.1);  // moving with the robot
  EXPECT_NEAR(w.sense(0).objects[0].range_m, (mouth(w, p) - p.position()).norm(), 0.01);
}

TEST(World, GoalInTheYellowGoalIsAGoalForBlue) {
  World w(FieldModel::standard(), make_scenario(1));
  place_holding(w, {0.5, 0.05, 0.0});
  w.set_command(0, {0.0, 0.0, 0.0, Action::kKick});
  EpisodeOutcome o = EpisodeOutcome::kRunning;
  for (int k = 0; k < 20 && o == EpisodeOutcome::kRunning; ++k) o = w.tick();
  EXPECT_EQ(o, EpisodeOutcome::kGoalFor);
  EXPECT_GT(w.ball_position().x, 1.0);
  run(w, 30);  // sticks
  EXPECT_EQ(w.outcome(), EpisodeOutcome::kGoalFor);
  w.reset_episode(3);
  EXPECT_EQ(w.outcome(), EpisodeOutcome::kRunning);
  EXPECT_EQ(w.tick_count(), 0u);
}

TEST(World, DribblingIntoTheGoalScores) {
  World w(FieldModel::standard(), make_scenario(1));
  place_holding(w, {0.4, -0.05, 0.0});
  w.set_command(0, {1.0, 0.0, 0.0, Action::kNone});
  EpisodeOutcome o = EpisodeOutcome::kRunning;
  for (int k = 0; k < 50 && o == EpisodeOutcome::kRunning; ++k) o = w.tick();
  EXPECT_EQ(o, EpisodeOutcome::kGoalFor);
  EXPECT_EQ(w.ball_holder(), 0);
}

TEST(World, GoalInTheBlueGoalIsAGoalAgainstBlue) {
  World w(FieldModel::standard(), make_scenario(1));
  place_holding(w, {-0.5, -0.05, kPi});
  w.set_command(0, {0.0, 0.0, 0.0, Action::kKick});
  EpisodeOutcome o = EpisodeOutcome::kRunning;
  for (int k = 0; k < 20 && o == EpisodeOutcome::kRunning; ++k) o = w.tick();
  EXPECT_EQ(o, EpisodeOutcome::kGoalAgainst);
  EXPECT_LT(w.ball_position().x, -1.0);
}

TEST(World, YellowAttackersScoreInTheBlueGoal) {
  Scenario s = make_scenario(1);
  s.attacking_team = Team::kYellow;
  World w(FieldModel::standard(), s);
  place_holding(w, {-0.5, 0.0, kPi});
  w.set_command(0, {0.0, 0.0, 0.0, Action::kKick});
  run(w, 20);
  EXPECT_EQ(w.outcome(), EpisodeOutcome::kGoalFor);
}

TEST(World, BallBouncesOffTheEndWallBesideTheGoal) {
  World w(FieldModel::standard(), make_scenario(1));
  place_holding(w, {0.4, 0.5, 0.0});
  w.set_command(0, {0.0, 0.0, 0.0, Action::kKick});
  run(w, 5);
  EXPECT_EQ(w.outcome(), EpisodeOutcome::kRunning);
  EXPECT_LT(w.ball_position().x, 1.0);
  EXPECT_LT(w.ball_velocity().x, 0.0);  // came back
}

TEST(World, Timeout) {
  Scenario s = make_scenario(1);
  s.episode_timeout_s = 1.0;
  World w(FieldModel::standard(), s);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(w.tick(), EpisodeOutcome::kRunning) << k;
  EXPECT_EQ(w.tick(), EpisodeOutcome::kTimeout);
  EXPECT_NEAR(w.episode_time_s(), 1.0, 1e-12);
  EXPECT_EQ(w.tick_count(), 10u);
  EXPECT_EQ(w.tick(), EpisodeOutcome::kTimeout);
}

struct Snapshot {
  std::vector<Pose2> poses;
  Vec2 ball;
};

std::vector<Snapshot> record(World& w, std::uint64_t seed, int ticks) {
  w.reset_episode(seed);
  std::vector<Snapshot> out;
  for (int k = 0; k < ticks; ++k) {
    for (std::size_t i = 0; i < w.robot_count(); ++i) {
      const double phase = 0.05 * k + static_cast<double>(i);
      w.set_command(i, {std::sin(phase), 0.5 * std::cos(phase), 0.7 * std::sin(2 * phase),
                        k % 37 == 0 ? Action::kKick : Action::kNone});
    }
    w.tick();
    for (std::size_t i = 0; i < w.robot_count(); ++i) w.sense(i);
    Snapshot s;
    for (std::size_t i = 0; i < w.robot_count(); ++i) s.poses.push_back(w.robot_pose(i));
    s.ball = w.ball_position();
    out.push_back(s);
  }
  return out;
}

Scenario noisy_scenario() {
  Scenario s = make_scenario(3);
  for (RobotSpec& r : s.robots) r.noise = RobotNoise{};  // the default, noisy robot
  s.robots[2].noise.turn_bias_rad_per_m = 0.3;
  return s;
}

void expect_identical(const std::vector<Snapshot>& a, const std::vector<Snapshot>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (std::size_t i = 0; i < a[k].poses.size(); ++i) {
      ASSERT_EQ(a[k].poses[i].x, b[k].poses[i].x) << "tick " << k << " robot " << i;
      ASSERT_EQ(a[k].poses[i].y, b[k].poses[i].y) << "tick " << k << " robot " << i;
      ASSERT_EQ(a[k].poses[i].theta, b[k].poses[i].theta) << "tick " << k << " robot " << i;
    }
    ASSERT_EQ(a[k].ball.x, b[k].ball.x) << "tick " << k;
    ASSERT_EQ(a[k].ball.y, b[k].ball.y) << "tick " << k;
  }
}

TEST(World, SameSeedSameTrajectories) {
  World a(FieldModel::standard(), noisy_scenario());
  World b(FieldModel::standard(), noisy_scenario());
  const auto ra = record(a, 42, 200);
  const auto rb = record(b, 42, 200);
  expect_identical(ra, rb);
  // A world that already ran another episode replays the same one after a reset.
  record(a, 7, 50);
  expect_identical(ra, record(a, 42, 200));
  // Something actually moved.
  EXPECT_GT((ra.back().poses[0].position() - ra.front().poses[0].position()).norm(), 0.05);
}

TEST(World, DifferentSeedsDifferentStarts) {
  World w(FieldModel::standard(), noisy_scenario());
  w.reset_episode(1);
  const Pose2 p1 = w.robot_pose(0);
  const Vec2 b1 = w.ball_position();
  w.reset_episode(2);
  const Pose2 p2 = w.robot_pose(0);
  EXPECT_TRUE(p1.x != p2.x || p1.y != p2.y || p1.theta != p2.theta);
  EXPECT_TRUE(b1.x != w.ball_position().x || b1.y != w.ball_position().y);
}

TEST(World, StartsAreInsideTheirRegionsAndDoNotOverlap) {
  Scenario s = make_scenario(3);
  for (RobotSpec& r : s.robots) r.start = {-0.8, 0.8, -0.6, 0.6, -kPi, kPi};
  s.ball_start = {-0.5, 0.5, -0.5, 0.5, 0, 0};
  World w(FieldModel::standard(), s);
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    w.reset_episode(seed);
    for (std::size_t i = 0; i < 3; ++i) {
      const Pose2 p = w.robot_pose(i);
      EXPECT_TRUE(std::abs(p.x) <= 0.8 && std::abs(p.y) <= 0.6) << seed;
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_GT((p.position() - w.robot_pose(j).position()).norm(), 0.35) << seed;
      }
      EXPECT_GT((w.ball_position() - p.position()).norm(), 0.2) << seed;
    }
    EXPECT_EQ(w.ball_holder(), -1);
    EXPECT_EQ(w.collisions(), 0);
  }
}

// Drives robot 0 straight ahead for `ticks`; returns its true and odometry-believed poses.
std::pair<Pose2, Pose2> drive_straight(const RobotNoise& noise, int ticks) {
  Scenario s = make_scenario(1);
  s.robots[0].noise = noise;
  World w(FieldModel::standard(), s);
  const Pose2 start{-0.8, -0.3, 0.0};
  w.place({start}, {0.5, 0.6});
  w.sense(0);
  Pose2 believed = start;
  w.set_command(0, {1.0, 0.0, 0.0, Action::kNone});
  for (int k = 0; k < ticks; ++k) {
    w.tick();
    believed = believed.compose(w.sense(0).odometry);
  }
  return {w.robot_pose(0), believed};
}

TEST(World, StraightRobotGoesStraight) {
  const auto [truth, believed] = drive_straight(no_noise(), 40);
  EXPECT_NEAR(truth.x, -0.8 + 0.25 * 4.0 - 0.5 * 0.25 * 0.3, 0.01);  // minus the ramp-up
  EXPECT_NEAR(truth.y, -0.3, 1e-3);
  EXPECT_NEAR(truth.theta, 0.0, 1e-3);
  EXPECT_NEAR(believed.x, truth.x, 1e-3);
  EXPECT_NEAR(believed.y, truth.y, 1e-3);
}

TEST(World, LimpingRobotVeersWhileOdometryBelievesStraight) {
  RobotNoise limp = no_noise();
  limp.turn_bias_rad_per_m = units::deg_to_rad(30.0);
  const auto [truth, believed] = drive_straight(limp, 40);
  EXPECT_GT(truth.theta, 0.35);  // ~0.5 rad after ~1 m
  EXPECT_GT(truth.y, -0.3 + 0.1);
  EXPECT_NEAR(believed.y, -0.3, 1e-6);
  EXPECT_NEAR(believed.theta, 0.0, 1e-6);
}

TEST(World, SlowRobotIsOverestimatedByOdometry) {
  RobotNoise slow = no_noise();
  slow.speed_scale = 0.5;
  const auto [truth, believed] = drive_straight(slow, 30);
  const double moved = truth.x + 0.8, thought = believed.x + 0.8;
  EXPECT_NEAR(moved, 0.5 * thought, 0.01);
}

TEST(World, OdometryRoughlyMatchesMotion) {
  Scenario s = make_scenario(1);
  s.robots[0].noise = RobotNoise{};  // default noise on motion and odometry
  World w(FieldModel::standard(), s);
  const Pose2 start{-0.5, -0.2, 0.2};
  w.place({start}, {0.5, 0.6});
  w.sense(0);
  Pose2 believed = start;
  w.set_command(0, {0.8, 0.3, 0.3, Action::kNone});
  for (int k = 0; k < 30; ++k) {
    w.tick();
    believed = believed.compose(w.sense(0).odometry);
  }
  const Pose2 truth = w.robot_pose(0);
  const double moved = (truth.position() - start.position()).norm();
  EXPECT_GT(moved, 0.4);
  EXPECT_LT((believed.position() - truth.position()).norm(), 0.1 * moved);
  EXPECT_LT(std::abs(wrap_angle(believed.theta - truth.theta)), 0.15);
}

TEST(World, OdometryIsAnIncrementSinceTheLastFrame) {
  World w(FieldModel::standard(), make_scenario(1));
  w.place({{-0.5, 0.0, kPi / 2}}, {0.5, 0.6});
  w.set_command(0, {1.0, 0.0, 0.0, Action::kNone});
  run(w, 10);
  const SensingFrame a = w.sense(0);
  EXPECT_GT(a.odometry.x, 0.1);  // forward in the robot frame, though it moved along +y
  EXPECT_NEAR(a.odometry.y, 0.0, 1e-9);
  const SensingFrame b = w.sense(0);  // nothing simulated since
  EXPECT_EQ(b.odometry.x, 0.0);
}

TEST(World, WallsContainRobots) {
  World w(FieldModel::standard(), make_scenario(2));
  w.place({{0.0, 0.3, kPi / 2}, {-0.5, 0.5, kPi}}, {0.5, -0.5});
  w.set_command(0, {1.0, 0.3, 0.0, Action::kNone});
  w.set_command(1, {1.0, 0.0, 0.0, Action::kNone});
  run(w, 100);
  const FieldModel f = FieldModel::standard();
  EXPECT_LT(w.robot_pose(0).y, f.half_width() - 0.08);
  EXPECT_GT(w.robot_pose(1).x, -f.half_length() + 0.08);
  EXPECT_NEAR(w.robot_pose(0).y, f.half_width() - 0.15, 0.03);  // nose at the wall
}

TEST(World, RobotCannotDriveThroughTheGoal) {
  World w(FieldModel::standard(), make_scenario(1));
  w.place({{0.7, 0.0, 0.0}}, {-0.5, 0.5});
  w.set_command(0, {1.0, 0.0, 0.0, Action::kNone});
  run(w, 60);
  const FieldModel f = FieldModel::standard();
  EXPECT_LT(w.robot_pose(0).x + 0.15, f.half_length() + f.goal_depth_m + 0.01);
}

TEST(World, HeldBallPushedIntoAWallStaysOnTheField) {
  World w(FieldModel::standard(), make_scenario(1));
  place_holding(w, {0.0, 0.3, kPi / 2});
  w.set_command(0, {1.0, 0.0, 0.0, Action::kNone});
  for (int k = 0; k < 50; ++k) {
    w.tick();
    ASSERT_LT(w.ball_position().y, 0.75 - 0.03) << k;
  }
}

TEST(World, RobotRobotContactsAreCounted) {
  World w(FieldModel::standard(), make_scenario(2));
  w.place({{-0.5, 0.0, 0.0}, {0.0, 0.0, kPi}}, {0.5, 0.6});
  EXPECT_EQ(w.collisions(), 0);
  w.set_command(0, {1.0, 0.0, 0.0, Action::kNone});
  w.set_command(1, {1.0, 0.0, 0.0, Action::kNone});
  run(w, 50);  // 5 s of shoving is one collision
  EXPECT_EQ(w.collisions(), 1);
  EXPECT_LT(w.robot_pose(0).x, w.robot_pose(1).x - 0.25);  // they did not pass through
  w.set_command(0, {-1.0, 0.0, 0.0, Action::kNone});
  w.set_command(1, {-1.0, 0.0, 0.0, Action::kNone});
  run(w, 10);
  w.set_command(0, {1.0, 0.0, 0.0, Action::kNone});
  w.set_command(1, {1.0, 0.0, 0.0, Action::kNone});
  run(w, 20);
  EXPECT_EQ(w.collisions(), 2);
  w.reset_episode(1);
  EXPECT_EQ(w.collisions(), 0);
}

// Pass obstacle (issue 3): past the robot in the way by the margin without touching it.
// A robot that brushes the obstacle and goes on past it has failed all the same.
TEST(World, PassObstacleIsPassingWithoutContact) {
  Scenario s = make_scenario(2);
  s.robots[1].team = Team::kYellow;  // the obstacle, standing still
  s.objective = Objective::kPassObstacle;
  World w(FieldModel::standard(), s);
  auto walk_by = [&](double lateral_m, double obstacle_heading_rad) {
    w.reset_episode(1);
    w.place({{-0.6, lateral_m, 0.0}, {0.0, 0.0, obstacle_heading_rad}}, {0.5, 0.6});
    w.set_command(0, {1.0, 0.0, 0.0, Action::kNone});
    EpisodeOutcome o = EpisodeOutcome::kRunning;
    for (int k = 0; k < 100 && o == EpisodeOutcome::kRunning; ++k) o = w.tick();
    return o;
  };
  EXPECT_EQ(walk_by(0.35, 0.0), EpisodeOutcome::kGoalFor);  // clear of it
  EXPECT_EQ(w.collisions(), 0);
  EXPECT_GT(w.robot_pose(0).x, 0.35 - 0.05);               // judged as soon as it is 0.35 m past
  EXPECT_EQ(walk_by(0.0, 0.0), EpisodeOutcome::kFailed);   // into it
  EXPECT_EQ(walk_by(0.16, 0.0), EpisodeOutcome::kFailed);  // brushing its side
  EXPECT_EQ(w.collisions(), 1);
  EXPECT_EQ(walk_by(0.22, kPi / 4), EpisodeOutcome::kFailed);  // its corner, turned
  EXPECT_EQ(walk_by(0.22, 0.0), EpisodeOutcome::kGoalFor);     // the same gap, not turned
}

// Sensing with a noise-free camera: landmarks in view and only those.
TEST(World, LandmarksOnlyInsideTheFieldOfView) {
  const FieldModel f = FieldModel::standard();
  World w(f, make_scenario(1));
  w.place({{0.1, -0.1, 0.4}}, {0.5, 0.6});
  const RobotSpec& spec = w.scenario().robots[0];
  std::vector<int> seen_count(f.landmarks.size(), 0);
  w.set_command(0, {0.0, 0.0, 0.3, Action::kNone});
  for (int k = 0; k < 40; ++k) {
    w.tick();
    const SensingFrame s = w.sense(0);
    const Pose2 me = w.robot_pose(0);
    EXPECT_LE(std::abs(s.head_pan_rad), spec.head_pan_amplitude_rad + 1e-12);
    std::vector<bool> reported(f.landmarks.size(), false);
    for (std::size_t j = 0; j < s.landmark_count; ++j) {
      const SeenLandmark& l = s.landmarks[j];
      ASSERT_GE(l.landmark_id, 0);
      ASSERT_LT(l.landmark_id, static_cast<int>(f.landmarks.size()));
      reported[static_cast<std::size_t>(l.landmark_id)] = true;
      ++seen_count[static_cast<std::size_t>(l.landmark_id)];
      const Polar truth =
          polar_from(me, f.landmarks[static_cast<std::size_t>(l.landmark_id)].position);
      EXPECT_NEAR(l.range_m, truth.range, 1e-9);
      EXPECT_NEAR(l.bearing_rad, truth.bearing, 1e-9);  // body frame, not camera frame
      EXPECT_LE(std::abs(wrap_angle(l.bearing_rad - s.head_pan_rad)), 0.5 * spec.fov_rad + 1e-9);
    }
    for (std::size_t id = 0; id < f.landmarks.size(); ++id) {
      const Polar truth = polar_from(me, f.landmarks[id].position);
      const bool in_view =
          std::abs(wrap_angle(truth.bearing - s.head_pan_rad)) < 0.5 * spec.fov_rad - 1e-6;
      if (in_view) {
        EXPECT_TRUE(reported[id]) << "landmark " << id << " tick " << k;
      }
    }
  }
  int distinct = 0;
  for (int c : seen_count) distinct += c > 0 ? 1 : 0;
  EXPECT_GE(distinct, 4);  // the head sweep and the turn show most of the field
}

TEST(World, NothingSeenWithZeroDetectionProbabilityExceptTheHeldBall) {
  Scenario s = make_scenario(2);
  s.robots[0].noise.detection_probability = 0.0;
  World w(FieldModel::standard(), s);
  const Pose2 p{-0.5, 0.0, 0.0};
  w.place({p, {0.3, 0.0, kPi}}, mouth(w, p));
  w.tick();
  const SensingFrame f = w.sense(0);
  EXPECT_EQ(f.landmark_count, 0u);
  ASSERT_EQ(f.object_count, 1u);
  EXPECT_EQ(f.objects[0].kind, ObjectKind::kBall);
  EXPECT_EQ(f.objects[0].bearing_rad, 0.0);
  EXPECT_NEAR(f.objects[0].range_m, 0.19, 0.02);
}

TEST(World, SeesBallAndRobotsWithTheirTeam) {
  World w(FieldModel::standard(), make_scenario(3));
  // Robot 0 looks along +x at time 0 (pan 0): ball ahead, yellow robot 2 ahead-left.
  w.place({{-0.6, 0.0, 0.0}, {-0.6, -0.6, 0.0}, {0.2, 0.15, kPi}}, {-0.2, -0.05});
  const SensingFrame f = w.sense(0);
  EXPECT_EQ(f.head_pan_rad, 0.0);
  bool ball = false, yellow = false;
  for (std::size_t j = 0; j < f.object_count; ++j) {
    const SeenObject& o = f.objects[j];
    if (o.kind == ObjectKind::kBall) {
      ball = true;
      EXPECT_NEAR(o.range_m, std::hypot(0.4, 0.05), 1e-5);
    }
    if (o.kind == ObjectKind::kRobot) {
      EXPECT_EQ(o.team, Team::kYellow);  // robot 1 (blue) is beside, out of view
      yellow = true;
      EXPECT_NEAR(o.bearing_rad, std::atan2(0.15, 0.8), 1e-5);
    }
  }
  EXPECT_TRUE(ball);
  EXPECT_TRUE(yellow);
}

TEST(World, RobotsOccludeWhatIsBehindThem) {
  World w(FieldModel::standard(), make_scenario(2));
  // Robot 1 stands between robot 0 and the yellow goal (landmark 5) and the ball.
  w.place({{-0.6, 0.0, 0.0}, {0.0, 0.0, kPi / 2}}, {0.5, 0.0});
  const SensingFrame f = w.sense(0);
  for (std::size_t j = 0; j < f.landmark_count; ++j) EXPECT_NE(f.landmarks[j].landmark_id, 5);
  ASSERT_EQ(f.object_count, 1u);
  EXPECT_EQ(f.objects[0].kind, ObjectKind::kRobot);
  // Robot 1 itself sees the ball? It looks along +y: no. Robot 0 moved aside sees the goal.
  w.place({{-0.6, 0.4, -0.3}, {0.0, 0.0, kPi / 2}}, {0.5, 0.0});
  const SensingFrame g = w.sense(0);
  bool goal = false;
  for (std::size_t j = 0; j < g.landmark_count; ++j) goal |= g.landmarks[j].landmark_id == 5;
  EXPECT_TRUE(goal);
}

TEST(World, BadIndicesAreHarmless) {
  World w(FieldModel::standard(), make_scenario(1));
  w.set_command(5, {1.0, 1.0, 1.0, Action::kKick});
  const SensingFrame f = w.sense(5);
  EXPECT_EQ(f.landmark_count, 0u);
  EXPECT_EQ(w.robot_pose(5).x, 0.0);
  w.set_command(0, {NAN, 7.0, -7.0, Action::kNone});
  w.tick();
  EXPECT_TRUE(std::isfinite(w.robot_pose(0).x));
}

}  // namespace
}  // namespace tacit::sim
