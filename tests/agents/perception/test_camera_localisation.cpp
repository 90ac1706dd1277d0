// The particle filter on what the camera sees (rendered images, the detector) instead of
// ready-made sightings: it converges from a uniform cloud and recovers from a kidnap.

#include <gtest/gtest.h>

#include "camera_eye.hpp"
#include "sim_robot.hpp"

namespace tacit::perception {
namespace {

using localization::ParticleFilter;
using localization::ParticleFilterParams;
using localization::PoseEstimateWithCovariance;
using localization::sim::position_error;
using localization::sim::SimRobot;
using localization::sim::SimRobotConfig;

constexpr double kConverged_m = 0.10;
constexpr double kDeg = kPi / 180.0;

struct CameraRun {
  explicit CameraRun(std::uint64_t seed)
      : field(FieldModel::standard()),
        robot(field, config(seed)),
        pf(with_goal_posts(field), params(seed)),
        eye(field) {
    pf.reset_uniform();
  }
  static SimRobotConfig config(std::uint64_t seed) {
    SimRobotConfig c;
    c.seed = 300 + seed;
    return c;
  }
  static ParticleFilterParams params(std::uint64_t seed) {
    ParticleFilterParams p;
    p.seed = seed;
    return p;
  }
  PoseEstimateWithCovariance step() {
    const CameraStep s = step_with_camera(robot, eye, 0.1, frame);
    seen += s.observations.size();
    pf.predict(s.odometry);
    pf.correct(s.observations);
    return pf.estimate();
  }
  FieldModel field;
  SimRobot robot;
  ParticleFilter pf;
  CameraEye eye;
  std::uint64_t frame = 0;
  std::size_t seen = 0;
};

class CameraLocalisation : public ::testing::TestWithParam<int> {};

TEST_P(CameraLocalisation, ConvergesAndRecoversFromAKidnap) {
  CameraRun run(static_cast<std::uint64_t>(GetParam()));
  // Converged within 5 s and staying within 10 cm for the next 10 s.
  int converged_from = 1;
  double worst_heading = 0;
  PoseEstimateWithCovariance e;
  for (int k = 1; k <= 150; ++k) {
    e = run.step();
    const double err = position_error(e.pose, run.robot.pose());
    if (err >= kConverged_m) converged_from = k + 1;
    if (k > 50) {
      worst_heading =
          std::max(worst_heading, localization::sim::heading_error(e.pose, run.robot.pose()));
    }
  }
  EXPECT_GT(run.seen, 75u) << "the camera saw too few landmarks to mean anything";  // ~0.7 a frame
  EXPECT_LE(converged_from, 50) << "not within 10 cm for good after 5 s";
  EXPECT_LT(worst_heading, 5 * kDeg);

  // Carried across the field and turned; odometry says nothing.
  const Pose2 before = run.robot.pose();
  const Pose2 after{-before.x, -before.y, wrap_angle(before.theta + 2.0)};
  ASSERT_GT(position_error(before, after), 0.5);
  run.robot.teleport(after);
  e = run.step();
  EXPECT_GT(position_error(e.pose, run.robot.pose()), 0.3) << "the filter cannot know yet";
  // Recovered = within 10 cm and staying there for 3 s, within 8 s.
  int recovered_at = 1000, held = 0;
  for (int k = 1; k <= 110; ++k) {
    e = run.step();
    if (position_error(e.pose, run.robot.pose()) < kConverged_m) {
      if (held++ == 0) recovered_at = k;
      if (held >= 30) break;
    } else {
      held = 0;
      recovered_at = 1000;
    }
  }
  EXPECT_LE(recovered_at, 80) << "no recovery within 8 s";
  RecordProperty("converged_from_step", converged_from);
  RecordProperty("recovery_steps", recovered_at);
}

INSTANTIATE_TEST_SUITE_P(Seeds, CameraLocalisation, ::testing::Range(0, 4));

}  // namespace
}  // namespace tacit::perception
