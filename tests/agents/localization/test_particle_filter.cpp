// Behaviour of the Monte Carlo localisation (sec. II) against a small simulated robot:
// global convergence, kidnap recovery, covariance, robustness to bad sightings, config.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "sim_robot.hpp"
#include "tacit/localization/particle_filter.hpp"

namespace tacit::localization {
namespace {

using sim::heading_error;
using sim::position_error;
using sim::SimRobot;
using sim::SimRobotConfig;

constexpr double kConverged_m = 0.10;
constexpr double kDeg = kPi / 180.0;

ParticleFilterParams params_with_seed(std::uint64_t seed) {
  ParticleFilterParams p;
  p.seed = seed;
  return p;
}

SimRobotConfig robot_with_seed(std::uint64_t seed) {
  SimRobotConfig c;
  c.seed = seed;
  return c;
}

// One control period: the robot moves and looks, the filter follows.
PoseEstimateWithCovariance step(SimRobot& robot, ParticleFilter& pf) {
  const sim::SimStep s = robot.step();
  pf.predict(s.odometry);
  pf.correct(s.observations);
  return pf.estimate();
}

bool is_psd(const Eigen::Matrix3d& c) {
  if (!c.isApprox(c.transpose(), 1e-12)) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c);
  return es.eigenvalues().minCoeff() >= -1e-12;
}

// --- 1. global localisation ----------------------------------------------------------------

class GlobalLocalisation : public ::testing::TestWithParam<int> {};

TEST_P(GlobalLocalisation, ConvergesWithinThreeSecondsAndStays) {
  const int seed = GetParam();
  const FieldModel field = FieldModel::standard();
  SimRobot robot(field, robot_with_seed(100 + seed));
  ParticleFilter pf(field, params_with_seed(seed));
  pf.reset_uniform();

  const PoseEstimateWithCovariance initial = pf.estimate();
  EXPECT_GT(initial.covariance(0, 0), 0.1) << "a uniform cloud must be wide";

  // Converged = within 10 cm from some step on, for a minute of walking. It must be so by
  // step 30 (3 s of sim time).
  int converged_from = 1;
  double worst_after = 0, worst_heading_after = 0;
  for (int k = 1; k <= 630; ++k) {
    const PoseEstimateWithCovariance e = step(robot, pf);
    const double err = position_error(e.pose, robot.pose());
    if (err >= kConverged_m) converged_from = k + 1;
    if (k >= 30) {
      worst_after = std::max(worst_after, err);
      worst_heading_after = std::max(worst_heading_after, heading_error(e.pose, robot.pose()));
    }
  }
  EXPECT_LE(converged_from, 30) << "not within 10 cm (for good) after 3 s of sim time";
  EXPECT_LT(worst_after, kConverged_m);
  EXPECT_LT(worst_heading_after, 5 * kDeg);
  RecordProperty("converged_from_step", converged_from);
}

INSTANTIATE_TEST_SUITE_P(Seeds, GlobalLocalisation, ::testing::Range(0, 8));

// --- 2. kidnapped robot ---------------------------------------------------------------------

// Recovered = within 10 cm and staying there for 3 s. Measured over 300 seeds with the
// default params: median 1.2 s, 90 % within 1.8 s, worst 3.9 s; hence the 5 s bound.
constexpr int kMaxRecoverySteps = 50;

// Steps after which the estimate is within 10 cm and stays there for 30 steps (a large
// number when that does not happen within 40 s).
int steps_to_recover(SimRobot& robot, ParticleFilter& pf) {
  constexpr int kHold = 30;
  int recovered_at = -1, held = 0;
  for (int k = 1; k <= 400; ++k) {
    const PoseEstimateWithCovariance e = step(robot, pf);
    if (position_error(e.pose, robot.pose()) < kConverged_m) {
      if (held++ == 0) recovered_at = k;
      if (held >= kHold) return recovered_at;
    } else {
      held = 0;
    }
  }
  return 1000;
}

class Kidnap : public ::testing::TestWithParam<int> {};

TEST_P(Kidnap, RecoversAfterTeleport) {
  const int seed = GetParam();
  const FieldModel field = FieldModel::standard();
  SimRobot robot(field, robot_with_seed(200 + seed));
  ParticleFilter pf(field, params_with_seed(seed));
  pf.reset_uniform();
  PoseEstimateWithCovariance e;
  // 10 s: converged, and the loop is at its widest (0.6 m radius).
  for (int k = 0; k < 100; ++k) e = step(robot, pf);
  ASSERT_LT(position_error(e.pose, robot.pose()), kConverged_m);

  // Carry the robot across the field and turn it; odometry says nothing.
  const Pose2 before = robot.pose();
  const Pose2 after{-before.x, -before.y, wrap_angle(before.theta + 2.0)};
  ASSERT_GT(position_error(before, after), 1.0);
  robot.teleport(after);

  e = step(robot, pf);
  EXPECT_GT(position_error(e.pose, robot.pose()), 0.5) << "the filter cannot know yet";

  const int recovered_at = steps_to_recover(robot, pf);
  EXPECT_LE(recovered_at, kMaxRecoverySteps) << "no recovery within 5 s";
  RecordProperty("recovery_steps", recovered_at);
}

INSTANTIATE_TEST_SUITE_P(Seeds, Kidnap, ::testing::Range(0, 6));

TEST(KidnapWithoutInjection, IsSlower) {
  // The same kidnap with injection switched off: the cloud only drifts over, which takes
  // longer than the bound above (5.5 - 7.7 s over 100 seeds). Shows the bound means something.
  const FieldModel field = FieldModel::standard();
  SimRobot robot(field, robot_with_seed(200));
  ParticleFilterParams p = params_with_seed(0);
  p.max_injection_fraction = 0;
  ParticleFilter pf(field, p);
  pf.reset_uniform();
  for (int k = 0; k < 100; ++k) step(robot, pf);
  const Pose2 before = robot.pose();
  robot.teleport({-before.x, -before.y, wrap_angle(before.theta + 2.0)});
  EXPECT_GT(steps_to_recover(robot, pf), kMaxRecoverySteps);
}

// --- 3. covariance and heading wrap ---------------------------------------------------------

TEST(ParticleFilterEstimate, CovarianceIsPsdAndShrinksWhenConverged) {
  const FieldModel field = FieldModel::standard();
  SimRobot robot(field, robot_with_seed(300));
  ParticleFilter pf(field, params_with_seed(3));
  pf.reset_uniform();
  const Eigen::Matrix3d wide = pf.estimate().covariance;
  EXPECT_TRUE(is_psd(wide));
  // Uniform over 2 x 1.5 m: var(x) = 2^2 / 12, var(y) = 1.5^2 / 12.
  EXPECT_NEAR(wide(0, 0), 4.0 / 12.0, 0.05);
  EXPECT_NEAR(wide(1, 1), 2.25 / 12.0, 0.03);
  EXPECT_GT(wide(2, 2), 1.0);  // headings uniform: large circular spread

  PoseEstimateWithCovariance e;
  for (int k = 0; k < 100; ++k) {
    e = step(robot, pf);
    ASSERT_TRUE(is_psd(e.covariance)) << "step " << k << "\n" << e.covariance;
  }
  EXPECT_LT(e.covariance.trace(), wide.trace() / 100);
  EXPECT_LT(std::sqrt(e.covariance(0, 0)), 0.10);
  EXPECT_LT(std::sqrt(e.covariance(1, 1)), 0.10);
  EXPECT_LT(std::sqrt(e.covariance(2, 2)), 5 * kDeg);
  // The cloud is honest about its error: the truth lies within a few sigma.
  const double sigma_xy = std::sqrt(e.covariance(0, 0) + e.covariance(1, 1));
  EXPECT_LT(position_error(e.pose, robot.pose()), 4 * sigma_xy + 0.02);
}

TEST(ParticleFilterEstimate, HeadingWrapsNearPi) {
  const FieldModel field = FieldModel::standard();
  for (const double theta : {kPi - 0.02, -kPi + 0.02, kPi}) {
    ParticleFilter pf(field, params_with_seed(4));
    pf.reset_around({0.3, -0.2, theta}, 0.02, 0.1);
    const float pi = static_cast<float>(kPi) + 1e-6f;
    EXPECT_TRUE((pf.thetas() >= -pi).all() && (pf.thetas() <= pi).all());
    const PoseEstimateWithCovariance e = pf.estimate();
    EXPECT_NEAR(wrap_angle(e.pose.theta - theta), 0.0, 0.02) << "theta " << theta;
    EXPECT_GE(e.pose.theta, -kPi);
    EXPECT_LT(e.pose.theta, kPi);
    // Residuals are wrapped: the spread is the 0.1 rad we asked for, not ~pi.
    EXPECT_NEAR(std::sqrt(e.covariance(2, 2)), 0.1, 0.01) << "theta " << theta;
    EXPECT_NEAR(e.pose.x, 0.3, 0.005);
    EXPECT_NEAR(e.pose.y, -0.2, 0.005);
    EXPECT_TRUE(is_psd(e.covariance));
  }
}

TEST(ParticleFilterEstimate, TracksRobotDrivingAcrossPi) {
  // Turning on the spot through +-pi: the estimate must follow without a jump.
  const FieldModel field = FieldModel::standard();
  ParticleFilter pf(field, params_with_seed(5));
  Pose2 truth{0.2, 0.1, kPi - 0.3};
  pf.reset_around(truth, 0.01, 0.01);
  for (int k = 0; k < 12; ++k) {
    const Pose2 delta{0.0, 0.0, 0.05};
    truth = truth.compose(delta);
    pf.predict(delta);
    std::vector<LandmarkObservation> obs;
    for (const Landmark& lm : field.landmarks) {
      const Polar p = polar_from(truth, lm.position);
      obs.push_back({lm.id, p.range, p.bearing});
    }
    pf.correct(obs);
    const PoseEstimateWithCovariance e = pf.estimate();
    EXPECT_LT(heading_error(e.pose, truth), 2 * kDeg) << "step " << k;
    EXPECT_LT(std::sqrt(e.covariance(2, 2)), 3 * kDeg) << "step " << k;
  }
  EXPECT_LT(truth.theta, 0) << "the test must cross pi";
}

// --- 4. bad observations ---------------------------------------------------------------------

TEST(ParticleFilterCorrect, IgnoresBadObservations) {
  const FieldModel field = FieldModel::standard();
  SimRobot robot(field, robot_with_seed(400));
  ParticleFilter pf(field, params_with_seed(6));
  ParticleFilter twin(field, params_with_seed(6));  // gets only the good sightings
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::vector<LandmarkObservation> junk = {
      {0, kNaN, 0.1}, {1, 1.0, kNaN}, {2, kInf, 0.0}, {3, 1.0, -kInf}, {42, 1.0, 0.2},
      {-1, 1.0, 0.2}, {6, 0.8, -0.1}, {4, 0.0, 0.3},  {5, -1.0, 0.3},  {1, 1e30, 0.1},
  };
  PoseEstimateWithCovariance e;
  for (int k = 0; k < 150; ++k) {
    const sim::SimStep s = robot.step();
    std::vector<LandmarkObservation> mixed = junk;
    mixed.insert(mixed.begin() + 3, s.observations.begin(), s.observations.end());
    pf.predict(s.odometry);
    twin.predict(s.odometry);
    pf.correct(mixed);
    twin.correct(s.observations);
    e = pf.estimate();
    ASSERT_TRUE(e.covariance.allFinite()) << "step " << k;
    ASSERT_TRUE(std::isfinite(e.pose.x) && std::isfinite(e.pose.y) && std::isfinite(e.pose.theta));
  }
  // The junk changed nothing at all: same particles as the twin, bit for bit.
  EXPECT_TRUE((pf.xs() == twin.xs()).all());
  EXPECT_TRUE((pf.ys() == twin.ys()).all());
  EXPECT_TRUE((pf.thetas() == twin.thetas()).all());
  EXPECT_TRUE((pf.weights() == twin.weights()).all());
  EXPECT_LT(position_error(e.pose, robot.pose()), kConverged_m);

  // A scan of nothing but junk (or nothing at all) leaves the filter untouched.
  const Eigen::ArrayXf xs = pf.xs(), ws = pf.weights();
  pf.correct(junk);
  pf.correct({});
  EXPECT_TRUE((pf.xs() == xs).all());
  EXPECT_TRUE((pf.weights() == ws).all());

  // Non-finite odometry is ignored too.
  pf.predict({kNaN, 0.0, 0.0});
  pf.predict({0.0, 0.0, kInf});
  pf.predict({1e30, 0.0, 0.0});
  EXPECT_TRUE((pf.xs() == xs).all());
  EXPECT_TRUE(pf.thetas().allFinite());
}

TEST(ParticleFilterCorrect, WeightsStayNormalisedAndFinite) {
  const FieldModel field = FieldModel::standard();
  ParticleFilter pf(field, params_with_seed(7));
  pf.reset_uniform();
  // A sighting no particle can explain well (far beyond the field) must not underflow
  // everything to zero or NaN: the log-weights are normalised stably.
  const std::vector<LandmarkObservation> far = {{0, 50.0, 0.0}, {5, 60.0, 1.0}};
  for (int k = 0; k < 5; ++k) {
    pf.predict({0.01, 0.0, 0.0});
    pf.correct(far);
    ASSERT_TRUE(pf.weights().allFinite());
    EXPECT_NEAR(pf.weights().sum(), 1.0, 1e-4);
    EXPECT_TRUE((pf.weights() >= 0).all());
    EXPECT_TRUE(pf.estimate().covariance.allFinite());
  }
  EXPECT_EQ(pf.size(), pf.params().num_particles);
}

// --- determinism ------------------------------------------------------------------------------

TEST(ParticleFilterDeterminism, SameSeedSameParticles) {
  const FieldModel field = FieldModel::standard();
  auto run = [&](std::uint64_t seed) {
    SimRobot robot(field, robot_with_seed(500));
    ParticleFilter pf(field, params_with_seed(seed));
    for (int k = 0; k < 50; ++k) step(robot, pf);
    return Eigen::ArrayXf(pf.xs());
  };
  const Eigen::ArrayXf a = run(11), b = run(11), c = run(12);
  EXPECT_TRUE((a == b).all());
  EXPECT_FALSE((a == c).all());
}

TEST(ParticleFilterReset, AroundAndUniform) {
  const FieldModel field = FieldModel::standard();
  ParticleFilterParams p = params_with_seed(8);
  p.num_particles = 4000;
  ParticleFilter pf(field, p);
  EXPECT_EQ(pf.size(), 4000);
  pf.reset_uniform();
  EXPECT_LE(pf.xs().abs().maxCoeff(), field.half_length());
  EXPECT_LE(pf.ys().abs().maxCoeff(), field.half_width());
  EXPECT_GT(pf.xs().abs().maxCoeff(), 0.95 * field.half_length());
  EXPECT_NEAR(pf.weights().sum(), 1.0, 1e-4);
  EXPECT_NEAR(pf.thetas().mean(), 0.0, 0.15);

  pf.reset_around({-0.5, 0.25, 1.0}, 0.05, 0.1);
  const PoseEstimateWithCovariance e = pf.estimate();
  EXPECT_NEAR(e.pose.x, -0.5, 0.005);
  EXPECT_NEAR(e.pose.y, 0.25, 0.005);
  EXPECT_NEAR(e.pose.theta, 1.0, 0.01);
  EXPECT_NEAR(std::sqrt(e.covariance(0, 0)), 0.05, 0.004);
  EXPECT_NEAR(std::sqrt(e.covariance(1, 1)), 0.05, 0.004);
  EXPECT_NEAR(std::sqrt(e.covariance(2, 2)), 0.1, 0.008);
  EXPECT_NEAR(e.covariance(0, 1), 0.0, 3e-4);

  // An unusable pose means "we know nothing".
  pf.reset_around({std::nan(""), 0.0, 0.0}, 0.05, 0.1);
  EXPECT_GT(pf.estimate().covariance(0, 0), 0.1);
  EXPECT_TRUE(pf.xs().allFinite());
}

TEST(ParticleFilterPredict, MovesCloudByOdometryInItsFrame) {
  const FieldModel field = FieldModel::standard();
  ParticleFilter pf(field, params_with_seed(9));
  Pose2 truth{0.0, 0.0, kPi / 2};
  pf.reset_around(truth, 0.001, 0.001);
  for (int k = 0; k < 10; ++k) {
    pf.predict({0.03, 0.01, 0.02});
    truth = truth.compose({0.03, 0.01, 0.02});
  }
  const PoseEstimateWithCovariance e = pf.estimate();
  EXPECT_NEAR(e.pose.x, truth.x, 0.01);
  EXPECT_NEAR(e.pose.y, truth.y, 0.01);
  EXPECT_NEAR(e.pose.theta, truth.theta, 0.02);
  EXPECT_LT(e.pose.x, -0.05);  // facing +y, moving "left" (+y in its frame) is -x
  // Without observations the cloud only grows.
  EXPECT_GT(e.covariance(0, 0) + e.covariance(1, 1), 2 * 0.001 * 0.001);
}

// A walker pushing against a robot it cannot move: its legs report a step forward every
// period while it stands (as the sim's gait odometry does in contact). It sees the landmarks
// a panning head shows it from where it really is.
double error_after_pushing(const ParticleFilterParams& params) {
  const FieldModel field = FieldModel::standard();
  SimRobotConfig look;  // camera, head and sighting noise as the sim robot's
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const Pose2 truth{0.6, 0.1, kPi};  // at its goal, facing the attacker
  ParticleFilter pf(field, params);
  pf.reset_around(truth, 0.02, 0.02);
  double worst = 0;
  for (int k = 1; k <= 50; ++k) {
    pf.predict({0.025, 0.0, 0.0});  // full speed ahead, says the gait
    const double t = k * look.control_period_s;
    const double pan =
        look.head_pan_amplitude_rad * std::sin(2.0 * kPi * t / look.head_pan_period_s);
    std::vector<LandmarkObservation> seen;
    for (const Landmark& lm : field.landmarks) {
      const Polar p = polar_from(truth, lm.position);
      if (p.range > look.max_range_m ||
          std::abs(wrap_angle(p.bearing - pan)) > 0.5 * look.camera_fov_rad) {
        continue;
      }
      seen.push_back({lm.id, p.range * (1.0 + look.range_noise_fraction * gauss(rng)),
                      wrap_angle(p.bearing + look.bearing_noise_rad * gauss(rng))});
    }
    pf.correct(seen);
    if (k >= 20) worst = std::max(worst, position_error(pf.estimate().pose, truth));
  }
  return worst;
}

TEST(ParticleFilterPredict, SlippingParticlesFollowAWalkerThatIsBlocked) {
  ParticleFilterParams slipping = params_with_seed(3);
  slipping.odom_slip_fraction = 0.5;
  slipping.odom_slip_min_scale = -1.0;
  const double with_slip = error_after_pushing(slipping);
  const double without = error_after_pushing(params_with_seed(3));
  // 5 s of pushing: the plain motion model believes the legs and walks off (2.5 cm a period
  // against the landmarks' pull); with slipping particles the cloud stays on the robot.
  EXPECT_LT(with_slip, 0.10);
  EXPECT_GT(without, 1.5 * with_slip);
}

// Walking freely (the odometry right to 5 %), the slipping share costs some precision: the
// landmarks alone hold the cloud's slipping half.
struct WalkErrors {
  double mean = 0, worst = 0;
};
WalkErrors walk_errors(const ParticleFilterParams& p, std::uint64_t seed) {
  const FieldModel field = FieldModel::standard();
  SimRobot robot(field, robot_with_seed(seed));
  ParticleFilter pf(field, p);
  pf.reset_uniform();
  WalkErrors e;
  int n = 0;
  for (int k = 1; k <= 300; ++k) {
    const double err = position_error(step(robot, pf).pose, robot.pose());
    if (k < 30) continue;
    e.mean += err, ++n;
    e.worst = std::max(e.worst, err);
  }
  e.mean /= n;
  return e;
}

TEST(ParticleFilterPredict, SlippingParticlesStillFollowAWalkingRobot) {
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    ParticleFilterParams p = params_with_seed(seed);
    const WalkErrors plain = walk_errors(p, seed);
    p.odom_slip_fraction = 0.5;
    p.odom_slip_min_scale = -1.0;
    const WalkErrors slipping = walk_errors(p, seed);
    std::printf("seed %d: mean %.3f worst %.3f m plain, mean %.3f worst %.3f m slipping\n",
                static_cast<int>(seed), plain.mean, plain.worst, slipping.mean, slipping.worst);
    EXPECT_LT(slipping.mean, 0.06) << "seed " << seed;
    EXPECT_LT(slipping.worst, 0.2) << "seed " << seed;
  }
}

// A walker pressed into a corner, facing it, seeing no landmark (its view is the walls): its
// legs report a step forward every period. The walls stop it, so the belief must too.
double distance_walked_off(const ParticleFilterParams& params) {
  const FieldModel field = FieldModel::standard();
  const Pose2 truth{field.half_length() - 0.16, field.half_width() - 0.12, kPi / 4};
  ParticleFilter pf(field, params);
  pf.reset_around(truth, 0.02, 0.02);
  for (int k = 0; k < 50; ++k) pf.predict({0.025, 0.0, 0.0});
  return position_error(pf.estimate().pose, truth);
}

TEST(ParticleFilterPredict, WallsStopTheCloudAsTheyStopTheRobot) {
  ParticleFilterParams free_to_leave = params_with_seed(21);
  free_to_leave.confine_to_field = false;
  const double unconfined = distance_walked_off(free_to_leave);
  const double confined = distance_walked_off(params_with_seed(21));
  // 5 s at full speed: 1.25 m through the walls without the field's bounds; with them the
  // cloud stays in the corner the robot is stuck in.
  EXPECT_GT(unconfined, 1.0);
  EXPECT_LT(confined, 0.10);

  const FieldModel field = FieldModel::standard();
  const ParticleFilterParams p = params_with_seed(22);
  ParticleFilter pf(field, p);
  pf.reset_uniform();
  for (int k = 0; k < 100; ++k) pf.predict({0.05, 0.02, 0.1});
  const float x_goal =
      static_cast<float>(field.half_length() + field.goal_depth_m - p.wall_clearance_m);
  const float y_max = static_cast<float>(field.half_width() - p.wall_clearance_m);
  EXPECT_LE(pf.xs().abs().maxCoeff(), x_goal + 1e-6f);
  EXPECT_LE(pf.ys().abs().maxCoeff(), y_max + 1e-6f);
  // Beyond a goal line only inside the mouth (the goal is open, its posts are not).
  const float x_line = static_cast<float>(field.half_length() - p.wall_clearance_m);
  const float mouth = static_cast<float>(0.5 * field.goal_width_m - p.wall_clearance_m);
  for (int i = 0; i < pf.size(); ++i) {
    if (std::abs(pf.xs()[i]) > x_line + 1e-6f) {
      ASSERT_LE(std::abs(pf.ys()[i]), mouth + 1e-6f) << "particle " << i;
    }
  }
}

TEST(ParticleFilterPredict, WallsKeepTheMotionAlongThem) {
  // Walking along the +y wall, inside the clearance band's edge: the bound does not slow it.
  const FieldModel field = FieldModel::standard();
  ParticleFilter pf(field, params_with_seed(23));
  Pose2 truth{-0.5, field.half_width() - 0.10, 0.0};
  pf.reset_around(truth, 0.001, 0.001);
  for (int k = 0; k < 20; ++k) {
    pf.predict({0.025, 0.0, 0.0});
    truth = truth.compose({0.025, 0.0, 0.0});
  }
  EXPECT_NEAR(pf.estimate().pose.x, truth.x, 0.02);
  EXPECT_LE(pf.estimate().pose.y, field.half_width() - pf.params().wall_clearance_m + 1e-6);
}

// A robot driven into the goal stops at the goal's back, not before the goal line.
TEST(ParticleFilterPredict, GoalMouthsAreOpen) {
  const FieldModel field = FieldModel::standard();
  ParticleFilter pf(field, params_with_seed(24));
  pf.reset_around({field.half_length() - 0.2, 0.0, 0.0}, 0.001, 0.001);
  for (int k = 0; k < 30; ++k) pf.predict({0.025, 0.0, 0.0});
  EXPECT_NEAR(pf.estimate().pose.x,
              field.half_length() + field.goal_depth_m - pf.params().wall_clearance_m, 0.01);
}

// Play goes on: a holder's cloud spread over the end of the field, where many particles put
// its ball in the goal. With the constraint those lose their weight; off (weight 1) they
// keep it.
TEST(ParticleFilterBallInPlay, AHeldBallIsNotInTheGoal) {
  const FieldModel field = FieldModel::standard();
  const Vec2 nose{0.19, 0.0};
  const Pose2 mouth{0.92, -0.05, 0.1};  // its ball at x 1.11: a goal
  ParticleFilterParams on = params_with_seed(26);
  on.ball_in_play_weight = 0.01;
  ParticleFilterParams off = params_with_seed(26);
  // The mouth's cloud: every particle puts the ball in the goal. Alone, nothing to choose
  // from: the constraint leaves it (the sighting, not the pose, would be off).
  ParticleFilter only_mouth(field, on);
  only_mouth.reset_around(mouth, 0.01, 0.02);
  only_mouth.constrain_ball(nose);
  EXPECT_NEAR(only_mouth.estimate().pose.x, mouth.x, 0.01);
  // A cloud spread over the end of the field: with the constraint, no particle that keeps
  // its weight has the ball in a goal or through a wall.
  for (const ParticleFilterParams& p : {on, off}) {
    ParticleFilter pf(field, p);
    pf.reset_around({0.85, -0.2, 0.3}, 0.12, 0.6);
    pf.constrain_ball(nose);
    double in_goal_weight = 0;
    for (int i = 0; i < pf.size(); ++i) {
      const Pose2 q{pf.xs()[i], pf.ys()[i], pf.thetas()[i]};
      const Vec2 b = q.to_world(nose);
      const bool in_goal = std::abs(b.y) <= 0.5 * field.goal_width_m &&
                           b.x > field.half_length() + p.ball_radius_m + p.ball_in_play_margin_m;
      if (in_goal) in_goal_weight += pf.weights()[i];
    }
    if (p.ball_in_play_weight < 1) {
      EXPECT_LT(in_goal_weight, 0.01);
    } else {
      EXPECT_GT(in_goal_weight, 0.1);  // the spread does put many balls in the goal
    }
  }
  // Over time, with the cloud fed no landmark: the corner's hypothesis outweighs the mouth's.
  ParticleFilter pf(field, on);
  pf.reset_around({0.86, -0.2, 0.3}, 0.08, 0.4);
  for (int k = 0; k < 10; ++k) {
    pf.predict({0.0, 0.0, 0.0}, false);
    pf.constrain_ball(nose);
  }
  const PoseEstimateWithCovariance e = pf.estimate();
  const Vec2 ball = e.pose.to_world(nose);
  EXPECT_FALSE(std::abs(ball.y) <= 0.5 * field.goal_width_m &&
               ball.x > field.half_length() + on.ball_radius_m + on.ball_in_play_margin_m)
      << "estimate " << e.pose.x << " " << e.pose.y << " " << e.pose.theta;
}

// A ball seen with a tolerance: a particle is only weighed down beyond it. The cloud is
// spread along x beside the mouth, facing the end wall, the ball seen 0.3 m ahead.
TEST(ParticleFilterBallInPlay, OnlyBeyondTheTolerance) {
  const FieldModel field = FieldModel::standard();
  ParticleFilterParams p = params_with_seed(27);
  p.ball_in_play_weight = 0.0;
  const Vec2 seen{0.3, 0.0};
  auto weight_through_wall = [&](double tolerance) {
    ParticleFilter pf(field, p);
    pf.reset_around({0.72, 0.5, 0.0}, 0.05, 0.0);
    pf.constrain_ball(seen, tolerance);
    double w = 0;
    for (int i = 0; i < pf.size(); ++i) {
      if (pf.xs()[i] + seen.x > field.half_length() + p.ball_in_play_margin_m + tolerance) {
        w += pf.weights()[i];
      }
    }
    EXPECT_TRUE(pf.weights().isFinite().all());
    return std::pair{w, pf.estimate().pose.x};
  };
  const auto [tight_w, tight_x] = weight_through_wall(0.0);
  EXPECT_LT(tight_w, 1e-6);
  EXPECT_LT(tight_x, 0.72 - 0.02);  // the cloud's far half is gone
  const auto [loose_w, loose_x] = weight_through_wall(0.3);
  EXPECT_NEAR(loose_x, 0.72, 0.01);  // nothing is beyond 0.3 m: nothing changes
  (void)loose_w;
  ParticleFilter pf(field, p);
  pf.reset_around({0.72, 0.5, 0.0}, 0.05, 0.0);
  for (const Vec2 bad : {Vec2{std::numeric_limits<double>::quiet_NaN(), 0.0},
                         Vec2{0.0, std::numeric_limits<double>::infinity()}}) {
    pf.constrain_ball(bad);
    EXPECT_TRUE(pf.weights().isFinite().all());
    EXPECT_NEAR(pf.estimate().pose.x, 0.72, 0.01);
  }
}

// --- 5. configuration -------------------------------------------------------------------------

TEST(ParticleFilterParams, FromConfigAcceptsValidMap) {
  const ConfigNode node = ConfigNode::from_string(R"(
num_particles: 500
odom_trans_sigma_per_m: 0.15
bearing_sigma_rad: 0.04
alpha_slow: 0.02
alpha_fast: 0.25
max_injection_fraction: 0.1
odom_slip_fraction: 0.5
odom_slip_min_scale: -1
confine_to_field: false
wall_clearance_m: 0.12
ball_in_play_weight: 0.05
ball_in_play_margin_m: 0.02
ball_radius_m: 0.05
seed: 99
)",
                                                  "pf.yaml");
  const ParticleFilterParams p = ParticleFilterParams::from_config(node);
  EXPECT_EQ(p.num_particles, 500);
  EXPECT_DOUBLE_EQ(p.odom_trans_sigma_per_m, 0.15);
  EXPECT_DOUBLE_EQ(p.bearing_sigma_rad, 0.04);
  EXPECT_DOUBLE_EQ(p.alpha_slow, 0.02);
  EXPECT_DOUBLE_EQ(p.alpha_fast, 0.25);
  EXPECT_DOUBLE_EQ(p.max_injection_fraction, 0.1);
  EXPECT_DOUBLE_EQ(p.odom_slip_fraction, 0.5);
  EXPECT_DOUBLE_EQ(p.odom_slip_min_scale, -1.0);
  EXPECT_FALSE(p.confine_to_field);
  EXPECT_DOUBLE_EQ(p.wall_clearance_m, 0.12);
  EXPECT_DOUBLE_EQ(p.ball_in_play_weight, 0.05);
  EXPECT_DOUBLE_EQ(p.ball_in_play_margin_m, 0.02);
  EXPECT_DOUBLE_EQ(p.ball_radius_m, 0.05);
  EXPECT_EQ(p.seed, 99u);
  // Keys left out keep their defaults.
  const ParticleFilterParams d;
  EXPECT_DOUBLE_EQ(p.range_sigma_fraction, d.range_sigma_fraction);
  EXPECT_DOUBLE_EQ(p.resample_ess_fraction, d.resample_ess_fraction);

  const ParticleFilterParams empty =
      ParticleFilterParams::from_config(ConfigNode::from_string("{}", "empty.yaml"));
  EXPECT_EQ(empty.num_particles, d.num_particles);
  EXPECT_EQ(empty.seed, d.seed);

  ParticleFilter pf(FieldModel::standard(), p);
  EXPECT_EQ(pf.size(), 500);
}

void expect_rejected(const std::string& yaml, const std::string& key) {
  try {
    ParticleFilterParams::from_config(ConfigNode::from_string(yaml, "pf.yaml"));
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.file(), "pf.yaml");
    EXPECT_GT(e.line(), 0);
  }
}

TEST(ParticleFilterParams, FromConfigRejectsBadValues) {
  expect_rejected("num_particles: 0\n", "num_particles");
  expect_rejected("num_particles: 100.5\n", "num_particles");
  expect_rejected("bearing_sigma_rad: -0.1\n", "bearing_sigma_rad");
  expect_rejected("range_sigma_min_m: 0\n", "range_sigma_min_m");
  expect_rejected("resample_ess_fraction: 1.5\n", "resample_ess_fraction");
  expect_rejected("odom_trans_sigma_per_m: .nan\n", "odom_trans_sigma_per_m");
  expect_rejected("alpha_fast: fast\n", "alpha_fast");
  expect_rejected("alpha_slow: 0.5\nalpha_fast: 0.1\n", "alpha_slow");
  expect_rejected("seed: -3\n", "seed");
  expect_rejected("odom_slip_fraction: 1.5\n", "odom_slip_fraction");
  expect_rejected("odom_slip_min_scale: -2\n", "odom_slip_min_scale");
  expect_rejected("wall_clearance_m: -0.1\n", "wall_clearance_m");
  expect_rejected("confine_to_field: maybe\n", "confine_to_field");
  expect_rejected("ball_in_play_weight: 1.5\n", "ball_in_play_weight");
  expect_rejected("ball_in_play_margin_m: -0.01\n", "ball_in_play_margin_m");
  expect_rejected("ball_radius_m: 0.6\n", "ball_radius_m");
}

TEST(ParticleFilterParams, FromConfigRejectsUnknownKey) {
  expect_rejected("num_particles: 100\nnum_particle: 100\n", "num_particle");
  expect_rejected("bearing_sigma: 0.1\n", "bearing_sigma");
}

}  // namespace
}  // namespace tacit::localization
