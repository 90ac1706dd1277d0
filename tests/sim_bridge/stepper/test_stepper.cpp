// The stepper against what it wraps: its frames and outcomes are a bare World's for the same
// seed and commands, and its camera images are the renderer's for the scene of the tick.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "tacit/camera/renderer.hpp"
#include "tacit/field.hpp"
#include "tacit/sim/stepper.hpp"
#include "tacit/sim/world.hpp"

namespace tacit::sim {
namespace {

// Three robots (two blue, one yellow) with the default noise and head scan, blue attacking.
Scenario make_scenario(SensingMode sensing) {
  Scenario s;
  s.name = "unit";
  s.sensing = sensing;
  s.episode_timeout_s = 8;
  s.ball_start = {-0.2, 0.2, -0.2, 0.2, 0, 0};
  for (int i = 0; i < 3; ++i) {
    RobotSpec r;
    r.id = "r" + std::to_string(i + 1);
    r.team = i < 2 ? Team::kBlue : Team::kYellow;
    r.config = "/dev/null";
    const double x = i < 2 ? -0.6 : 0.6, y = -0.4 + 0.4 * i;
    r.start = {x - 0.1, x + 0.1, y - 0.1, y + 0.1, -0.5, 0.5};
    s.robots.push_back(r);
  }
  return s;
}

// A command that differs per robot and tick, kicks now and then.
Command command_for(std::size_t robot, std::uint64_t tick) {
  const double t = static_cast<double>(tick);
  return {std::sin(0.1 * t + static_cast<double>(robot)), 0.5 * std::cos(0.07 * t),
          0.6 * std::sin(0.05 * t + 2.0 * static_cast<double>(robot)),
          tick % 25 == 0 ? Action::kKick : Action::kNone};
}

void expect_same_frame(const SensingFrame& a, const SensingFrame& b) {
  EXPECT_EQ(a.odometry.x, b.odometry.x);
  EXPECT_EQ(a.odometry.y, b.odometry.y);
  EXPECT_EQ(a.odometry.theta, b.odometry.theta);
  EXPECT_EQ(a.head_pan_rad, b.head_pan_rad);
  EXPECT_EQ(a.holding_ball, b.holding_ball);
  ASSERT_EQ(a.landmark_count, b.landmark_count);
  for (std::size_t k = 0; k < a.landmark_count; ++k) {
    EXPECT_EQ(a.landmarks[k].landmark_id, b.landmarks[k].landmark_id);
    EXPECT_EQ(a.landmarks[k].bearing_rad, b.landmarks[k].bearing_rad);
    EXPECT_EQ(a.landmarks[k].range_m, b.landmarks[k].range_m);
  }
  ASSERT_EQ(a.object_count, b.object_count);
  for (std::size_t k = 0; k < a.object_count; ++k) {
    EXPECT_EQ(a.objects[k].kind, b.objects[k].kind);
    EXPECT_EQ(a.objects[k].team, b.objects[k].team);
    EXPECT_EQ(a.objects[k].bearing_rad, b.objects[k].bearing_rad);
    EXPECT_EQ(a.objects[k].range_m, b.objects[k].range_m);
  }
}

bool same_image(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

TEST(Stepper, SensesStepsAndEndsAsTheWorldDoes) {
  const Scenario scenario = make_scenario(SensingMode::kDetections);
  const FieldModel field = FieldModel::standard();
  Stepper stepper(field, scenario);
  World world(field, scenario);
  EXPECT_FALSE(stepper.has_camera());
  EXPECT_EQ(stepper.camera_model(), nullptr);
  ASSERT_EQ(stepper.robot_count(), 3u);
  for (const std::uint64_t seed : {episode_seed(1, 0), episode_seed(1, 1)}) {
    stepper.reset_episode(seed);
    world.reset_episode(seed);
    EXPECT_EQ(stepper.episode_seed(), seed);
    EXPECT_EQ(stepper.tick(), 0u);
    EpisodeOutcome outcome = EpisodeOutcome::kRunning;
    std::uint64_t ticks = 0;
    while (outcome == EpisodeOutcome::kRunning) {
      EXPECT_EQ(stepper.tick(), ticks);
      EXPECT_EQ(stepper.stamp_s(), static_cast<double>(ticks) * scenario.control_period_s);
      stepper.sense();
      for (std::size_t i = 0; i < 3; ++i) {
        expect_same_frame(stepper.frame(i), world.sense(i));
        stepper.set_command(i, command_for(i, ticks));
        world.set_command(i, command_for(i, ticks));
      }
      outcome = stepper.step();
      ASSERT_EQ(outcome, world.tick());
      ++ticks;
      for (std::size_t i = 0; i < 3; ++i) {
        const Pose2 a = stepper.world().robot_pose(i), b = world.robot_pose(i);
        ASSERT_EQ(a.x, b.x);
        ASSERT_EQ(a.y, b.y);
        ASSERT_EQ(a.theta, b.theta);
      }
      ASSERT_EQ(stepper.world().ball_position().x, world.ball_position().x);
      ASSERT_EQ(stepper.world().ball_holder(), world.ball_holder());
    }
    EXPECT_GT(ticks, 10u);
    EXPECT_EQ(stepper.world().collisions(), world.collisions());
  }
}

TEST(Stepper, OneCallTickIsSenseCommandsStep) {
  const Scenario scenario = make_scenario(SensingMode::kDetections);
  const FieldModel field = FieldModel::standard();
  Stepper by_parts(field, scenario), whole(field, scenario);
  by_parts.reset_episode(7);
  whole.reset_episode(7);
  for (int k = 0; k < 40; ++k) {
    by_parts.sense();
    for (std::size_t i = 0; i < 3; ++i) by_parts.set_command(i, command_for(i, by_parts.tick()));
    const EpisodeOutcome a = by_parts.step();
    std::vector<std::size_t> asked;
    const EpisodeOutcome b = whole.step([&](std::size_t i, const SensingFrame& f) {
      expect_same_frame(f, by_parts.frame(i));
      asked.push_back(i);
      return command_for(i, whole.tick());
    });
    EXPECT_EQ(asked, (std::vector<std::size_t>{0, 1, 2}));
    ASSERT_EQ(a, b);
    ASSERT_EQ(by_parts.world().robot_pose(1).x, whole.world().robot_pose(1).x);
  }
}

TEST(Stepper, HaltStandsTheRobotStill) {
  const Scenario scenario = make_scenario(SensingMode::kDetections);
  Stepper stepper(FieldModel::standard(), scenario);
  stepper.reset_episode(3);
  for (int k = 0; k < 10; ++k) {
    stepper.sense();
    stepper.set_command(0, {1.0, 0, 0, Action::kNone});
    stepper.step();
  }
  stepper.halt(0);
  const Pose2 before = stepper.world().robot_pose(0);
  stepper.step();
  EXPECT_LT((stepper.world().robot_pose(0).position() - before.position()).norm(), 1e-3);
}

// The scene the stepper's camera must see at the tick just sensed, built by hand.
camera::CameraScene expected_scene(const Stepper& s, std::size_t i, double previous_pan,
                                   std::vector<camera::SceneRobot>& others) {
  const auto& robots = s.world().scenario().robots;
  others.clear();
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (j != i) others.push_back({s.world().robot_pose(j), robots[j].team});
  }
  const SensingFrame& f = s.frame(i);
  camera::CameraScene scene;
  scene.viewer = s.world().robot_pose(i);
  scene.head_pan_rad = f.head_pan_rad;
  scene.yaw_rate_radps = (f.odometry.theta + wrap_angle(f.head_pan_rad - previous_pan)) /
                         s.world().scenario().control_period_s;
  scene.others = others;
  scene.ball = s.world().ball_position();
  scene.frame_seed = s.episode_seed() + s.tick() * robots.size() + i;
  return scene;
}

TEST(Stepper, RendersEachRobotsCameraFromTheTicksScene) {
  Scenario scenario = make_scenario(SensingMode::kCamera);
  scenario.camera.pixel_noise = 4.0;
  scenario.camera.exposure_s = 0.01;  // a turn smears the image by a few pixels
  const FieldModel field = FieldModel::standard();
  Stepper stepper(field, scenario);
  ASSERT_TRUE(stepper.has_camera());
  ASSERT_NE(stepper.camera_model(), nullptr);
  camera::CameraRenderer renderer(
      field, CameraModel::ers7(),
      camera::CameraNoise{scenario.camera.pixel_noise, scenario.camera.exposure_s});
  std::vector<double> previous_pan(3, 0.0);
  std::vector<camera::SceneRobot> others;
  cv::Mat got, want;
  for (const std::uint64_t seed : {11u, 12u}) {
    stepper.reset_episode(seed);
    std::fill(previous_pan.begin(), previous_pan.end(), 0.0);  // the head scan restarts
    for (int k = 0; k < 25; ++k) {
      stepper.sense();
      for (std::size_t i = 0; i < 3; ++i) {
        ASSERT_TRUE(stepper.render(i, got));
        renderer.render(expected_scene(stepper, i, previous_pan[i], others), want);
        previous_pan[i] = stepper.frame(i).head_pan_rad;
        ASSERT_TRUE(same_image(got, want)) << "seed " << seed << " tick " << k << " robot " << i;
        EXPECT_EQ(got.cols, stepper.camera_model()->width_px);
        EXPECT_EQ(got.rows, stepper.camera_model()->height_px);
        stepper.set_command(i, command_for(i, stepper.tick()));
      }
      stepper.step();
    }
  }
  EXPECT_FALSE(stepper.render(3, got));  // no such robot
}

TEST(Stepper, RendersIntoAWrappedBufferInPlace) {
  const Scenario scenario = make_scenario(SensingMode::kCamera);
  Stepper stepper(FieldModel::standard(), scenario);
  stepper.reset_episode(5);
  stepper.sense();
  const CameraModel& cam = *stepper.camera_model();
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(cam.width_px * cam.height_px * 3));
  cv::Mat wrapped(cam.height_px, cam.width_px, CV_8UC3, buffer.data());
  ASSERT_TRUE(stepper.render(0, wrapped));
  EXPECT_EQ(wrapped.data, buffer.data());
  cv::Mat own;
  stepper.render(0, own);
  EXPECT_TRUE(same_image(wrapped, own));
}

TEST(Stepper, AnEpisodesImagesDependOnItsSeedNotOnTheEpisodesBefore) {
  const Scenario scenario = make_scenario(SensingMode::kCamera);
  const FieldModel field = FieldModel::standard();
  Stepper fresh(field, scenario), used(field, scenario);
  used.reset_episode(99);
  for (int k = 0; k < 17; ++k) {
    used.step([](std::size_t i, const SensingFrame&) { return command_for(i, 7); });
  }
  // At 1.7 s the head's scan (period 2 s) is far from where a fresh stepper's starts: the
  // first frame's blur must still be the fresh one's (no pan carried over from before).
  used.sense();
  fresh.reset_episode(42);
  used.reset_episode(42);
  cv::Mat a, b;
  for (int k = 0; k < 10; ++k) {
    fresh.sense();
    used.sense();
    for (std::size_t i = 0; i < 3; ++i) {
      ASSERT_TRUE(fresh.render(i, a));
      ASSERT_TRUE(used.render(i, b));
      ASSERT_TRUE(same_image(a, b)) << "tick " << k << " robot " << i;
      fresh.set_command(i, command_for(i, fresh.tick()));
      used.set_command(i, command_for(i, used.tick()));
    }
    fresh.step();
    used.step();
  }
  // Another seed, another picture (the noise, and the starts).
  Stepper other(field, scenario);
  other.reset_episode(43);
  other.sense();
  fresh.reset_episode(42);
  fresh.sense();
  ASSERT_TRUE(other.render(0, a));
  ASSERT_TRUE(fresh.render(0, b));
  EXPECT_FALSE(same_image(a, b));
}

TEST(Stepper, DetectionsOnlyHasNoCameraUnlessAsked) {
  const Scenario scenario = make_scenario(SensingMode::kDetections);
  Stepper with(FieldModel::standard(), scenario, /*camera=*/true);
  EXPECT_TRUE(with.has_camera());
  Stepper without(FieldModel::standard(), make_scenario(SensingMode::kCamera), /*camera=*/false);
  EXPECT_FALSE(without.has_camera());
  without.sense();
  cv::Mat out;
  EXPECT_FALSE(without.render(0, out));
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace tacit::sim
