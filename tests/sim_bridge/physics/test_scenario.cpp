// Scenario files: the shipped ones load, and bad ones fail naming file, line and key.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tacit/config.hpp"
#include "tacit/sim/scenario.hpp"
#include "tacit/units.hpp"

namespace tacit::sim {
namespace {

const std::string kGood = R"(name: unit
clock: lockstep
sensing: detections
control_period_s: 0.1
physics_substeps: 10
episodes: 3
episode_timeout_s: 60
seed: 5
attacking_team: blue
command_timeout_s: 0.3
ball:
  start: {x: [-0.1, 0.1], y: [-0.1, 0.1]}
  kick_speed_mps: 1.4
  pass_speed_mps: 1.0
robots:
  - id: r1
    team: blue
    config: agents/placeholder_attacker.yaml
    start: {x: [-0.9, -0.5], y: [0.2, 0.6], theta_deg: [-30, 30]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9, speed_scale: 1.0, turn_bias_deg_per_m: 10}
  - id: r3
    team: yellow
    config: /abs/defender.yaml
    start: {x: 0.7, y: 0, theta_deg: 180}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

Scenario parse(const std::string& text) {
  return Scenario::from_config(ConfigNode::from_string(text, "bad.yaml"));
}

// Parsing `text` fails with a ConfigError whose key is `key`, naming the file and a line.
void expect_error(const std::string& text, const std::string& key, int line = -1) {
  try {
    parse(text);
    ADD_FAILURE() << "accepted; expected an error about " << key;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(Scenario, GoodTextLoads) {
  const Scenario s = parse(kGood);
  EXPECT_EQ(s.name, "unit");
  EXPECT_EQ(s.file, "bad.yaml");
  EXPECT_EQ(s.clock, ClockMode::kLockstep);
  EXPECT_EQ(s.sensing, SensingMode::kDetections);
  EXPECT_EQ(s.episodes, 3);
  EXPECT_EQ(s.seed, 5u);
  EXPECT_EQ(s.attacking_team, Team::kBlue);
  EXPECT_DOUBLE_EQ(s.ball_start.x_min_m, -0.1);
  EXPECT_DOUBLE_EQ(s.ball_kick_speed_mps, 1.4);
  ASSERT_EQ(s.robots.size(), 2u);
  const RobotSpec& r1 = s.robots[0];
  EXPECT_EQ(r1.id, "r1");
  EXPECT_EQ(r1.team, Team::kBlue);
  EXPECT_EQ(r1.config, shipped_path("agents/placeholder_attacker.yaml"));
  EXPECT_TRUE(std::filesystem::path(r1.config).is_absolute()) << r1.config;
  EXPECT_DOUBLE_EQ(r1.start.theta_min_rad, units::deg_to_rad(-30));
  EXPECT_DOUBLE_EQ(r1.noise.bearing_rad, units::deg_to_rad(2));
  EXPECT_DOUBLE_EQ(r1.noise.turn_bias_rad_per_m, units::deg_to_rad(10));
  EXPECT_DOUBLE_EQ(r1.noise.detection_probability, 0.9);
  const RobotSpec& r3 = s.robots[1];
  EXPECT_EQ(r3.config, "/abs/defender.yaml");
  EXPECT_DOUBLE_EQ(r3.start.x_min_m, 0.7);  // a single number is a fixed value
  EXPECT_DOUBLE_EQ(r3.start.x_max_m, 0.7);
  EXPECT_DOUBLE_EQ(r3.start.theta_max_rad, kPi);
  EXPECT_EQ(s.robot_index("r3"), 1);
  EXPECT_EQ(s.robot_index("r2"), -1);
}

TEST(Scenario, OptionalKeysHaveDefaults) {
  std::string t = kGood;
  for (const char* line :
       {"sensing: detections\n", "control_period_s: 0.1\n", "physics_substeps: 10\n",
        "attacking_team: blue\n", "command_timeout_s: 0.3\n", "  kick_speed_mps: 1.4\n"}) {
    t = replace(t, line, "");
  }
  const Scenario s = parse(t);
  EXPECT_DOUBLE_EQ(s.control_period_s, 0.1);
  EXPECT_EQ(s.physics_substeps, 10);
  EXPECT_EQ(s.attacking_team, Team::kBlue);
  EXPECT_DOUBLE_EQ(s.ball_kick_speed_mps, 1.4);
  EXPECT_DOUBLE_EQ(s.robots[1].noise.detection_probability, RobotNoise{}.detection_probability);
}

// The training scenarios' warm-up waits for the trainer's reader of the truth (tacit train):
// without it, a trainer that joined late never answered the first truth, and the run changed.
TEST(Scenario, TruthReadersDefaultsToNoneAndTrainingScenariosWaitForTheTrainer) {
  EXPECT_EQ(parse(kGood).truth_readers, 0);
  EXPECT_EQ(parse(replace(kGood, "episodes: 3\n", "episodes: 3\ntruth_readers: 2\n")).truth_readers,
            2);
  expect_error(replace(kGood, "episodes: 3\n", "episodes: 3\ntruth_readers: -1\n"),
               "truth_readers");
  for (const char* b : {"get_object", "avoid_object", "go_sideline", "move_in_parallel",
                        "defend_object", "defend_object_corrective"}) {
    const std::string file = std::string("scenarios/train_") + b + ".yaml";
    EXPECT_EQ(Scenario::load(shipped_path(file)).truth_readers, 1) << file;
  }
}

TEST(Scenario, ShippedTest2Loads) {
  const Scenario s = Scenario::load(shipped_path("scenarios/test2.yaml"));
  EXPECT_EQ(s.name, "test2");
  EXPECT_EQ(s.clock, ClockMode::kLockstep);
  EXPECT_EQ(s.file, shipped_path("scenarios/test2.yaml"));
  ASSERT_EQ(s.robots.size(), 3u);
  EXPECT_EQ(s.robots[0].id, "r1");
  EXPECT_EQ(s.robots[1].id, "r2");
  EXPECT_EQ(s.robots[2].id, "r3");
  EXPECT_EQ(s.robots[0].team, Team::kBlue);
  EXPECT_EQ(s.robots[1].team, Team::kBlue);
  EXPECT_EQ(s.robots[2].team, Team::kYellow);
  EXPECT_EQ(s.attacking_team, Team::kBlue);
  EXPECT_EQ(s.robots[0].config, shipped_path("agents/test2_attacker.yaml"));
  EXPECT_EQ(s.robots[2].config, shipped_path("agents/test2_defender.yaml"));
  for (int i = 0; i < 2; ++i) EXPECT_LT(s.robots[i].start.x_max_m, 0.0);  // blue half
  EXPECT_GT(s.robots[2].start.x_min_m, 0.5);                              // near yellow goal
}

TEST(Scenario, ShippedRealtimeAndSmokeLoad) {
  const Scenario rt = Scenario::load(shipped_path("scenarios/test2_realtime.yaml"));
  EXPECT_EQ(rt.clock, ClockMode::kRealTime);
  EXPECT_EQ(rt.robots.size(), 3u);
  const Scenario smoke = Scenario::load(shipped_path("scenarios/smoke3.yaml"));
  EXPECT_EQ(smoke.name, "smoke3");
  EXPECT_EQ(smoke.clock, ClockMode::kLockstep);
  EXPECT_EQ(smoke.robots.size(), 3u);
  EXPECT_EQ(smoke.episodes, 1);
  EXPECT_DOUBLE_EQ(smoke.episode_timeout_s, 20.0);
}

TEST(Scenario, CameraSensingIsAccepted) {
  EXPECT_EQ(parse(replace(kGood, "sensing: detections", "sensing: camera")).sensing,
            SensingMode::kCamera);
  const Scenario s = parse(replace(kGood, "sensing: detections",
                                   "sensing: camera\ncamera: {pixel_noise: 5, exposure_s: 0}"));
  EXPECT_DOUBLE_EQ(s.camera.pixel_noise, 5.0);
  EXPECT_DOUBLE_EQ(s.camera.exposure_s, 0.0);
  EXPECT_DOUBLE_EQ(parse(kGood).camera.pixel_noise, CameraSensor{}.pixel_noise);
  expect_error(replace(kGood, "sensing: detections", "camera: {noise: 5}"), "camera.noise");
  expect_error(replace(kGood, "sensing: detections", "camera: {exposure_s: 1}"),
               "camera.exposure_s");
}

TEST(Scenario, EvaluateSectionNamesRobotsOfTheScenario) {
  const Scenario s = parse(kGood +
                           "evaluate:\n"
                           "  parallel:\n"
                           "    - {robot: r1, reference: r3, distance_m: 0.5}\n"
                           "  defend:\n"
                           "    - {robot: r3, tolerance_m: 0.2}\n");
  ASSERT_EQ(s.evaluate.parallel.size(), 1u);
  EXPECT_EQ(s.evaluate.parallel[0].reference, "r3");
  EXPECT_DOUBLE_EQ(s.evaluate.parallel[0].distance_m, 0.5);
  EXPECT_DOUBLE_EQ(s.evaluate.parallel[0].tolerance_m, 0.15);  // default
  ASSERT_EQ(s.evaluate.defend.size(), 1u);
  EXPECT_DOUBLE_EQ(s.evaluate.defend[0].tolerance_m, 0.2);
  EXPECT_TRUE(parse(kGood).evaluate.empty());
  expect_error(kGood + "evaluate:\n  defend:\n    - {robot: r9}\n", "evaluate.defend[0].robot");
  expect_error(kGood + "evaluate:\n  parallel:\n    - {robot: r1, reference: r1}\n",
               "evaluate.parallel[0].reference");
  expect_error(kGood + "evaluate:\n  judge: {}\n", "evaluate.judge");
}

TEST(Scenario, MissingKeys) {
  expect_error(replace(kGood, "name: unit\n", ""), "name");
  expect_error(replace(kGood, "episode_timeout_s: 60\n", ""), "episode_timeout_s");
  expect_error(kGood.substr(0, kGood.find("robots:")), "robots");
  expect_error(replace(kGood, "    team: yellow\n", ""), "robots[1].team");
  expect_error(replace(kGood, ", theta_deg: [-30, 30]", ""), "robots[0].start.theta_deg");
  expect_error(replace(kGood, "  start: {x: [-0.1, 0.1], y: [-0.1, 0.1]}\n", ""), "ball.start");
}

TEST(Scenario, WrongTypes) {
  expect_error(replace(kGood, "episodes: 3", "episodes: many"), "episodes", 6);
  expect_error(replace(kGood, "episodes: 3", "episodes: 2.5"), "episodes");
  expect_error(replace(kGood, "seed: 5", "seed: -1"), "seed");
  expect_error(replace(kGood, "control_period_s: 0.1", "control_period_s: fast"),
               "control_period_s");
  expect_error(replace(kGood, "y: [0.2, 0.6]", "y: [0.2, high]"), "robots[0].start.y");
  expect_error(replace(kGood, "y: [0.2, 0.6]", "y: [0.2, 0.4, 0.6]"), "robots[0].start.y");
  expect_error(kGood.substr(0, kGood.find("robots:")) + "robots: 3\n", "robots");
  expect_error(replace(kGood,
                       "ball:\n  start: {x: [-0.1, 0.1], y: [-0.1, 0.1]}\n"
                       "  kick_speed_mps: 1.4\n  pass_speed_mps: 1.0\n",
                       "ball: 5\n"),
               "ball");
  expect_error(replace(kGood, "bearing_deg: 2", "bearing_deg: .nan"),
               "robots[0].noise.bearing_deg");
}

TEST(Scenario, UnknownKeys) {
  expect_error(replace(kGood, "seed: 5\n", "seed: 5\nsede: 6\n"), "sede", 9);
  expect_error(replace(kGood, "    team: blue\n", "    team: blue\n    colour: red\n"),
               "robots[0].colour");
  expect_error(replace(kGood, "speed_scale: 1.0", "speed_scael: 1.0"),
               "robots[0].noise.speed_scael");
  expect_error(replace(kGood, "y: [-0.1, 0.1]}", "y: [-0.1, 0.1], theta_deg: 0}"),
               "ball.start.theta_deg");
}

TEST(Scenario, BadValues) {
  expect_error(replace(kGood, "team: yellow", "team: green"), "robots[1].team");
  expect_error(replace(kGood, "attacking_team: blue", "attacking_team: red"), "attacking_team");
  expect_error(replace(kGood, "clock: lockstep", "clock: fast"), "clock");
  expect_error(replace(kGood, "sensing: detections", "sensing: lidar"), "sensing");
  expect_error(replace(kGood, "id: r3", "id: r1"), "robots[1].id");
  expect_error(replace(kGood, "id: r3", "id: R3"), "robots[1].id");
  expect_error(replace(kGood, "id: r3", "id: \"\""), "robots[1].id");
  expect_error(replace(kGood, "name: unit", "name: \"\""), "name");
  expect_error(replace(kGood, "detection_probability: 0.9", "detection_probability: 1.5"),
               "robots[0].noise.detection_probability");
  expect_error(replace(kGood, "physics_substeps: 10", "physics_substeps: 0"), "physics_substeps");
  expect_error(replace(kGood, "episode_timeout_s: 60", "episode_timeout_s: -1"),
               "episode_timeout_s");
  const std::string no_robots = kGood.substr(0, kGood.find("robots:")) + "robots: []\n";
  expect_error(no_robots, "robots");
}

TEST(Scenario, RegionsOutsideTheField) {
  expect_error(replace(kGood, "x: [-0.9, -0.5]", "x: [-1.5, -0.5]"), "robots[0].start.x", 19);
  expect_error(replace(kGood, "y: [0.2, 0.6]", "y: [0.2, 0.8]"), "robots[0].start.y");
  expect_error(replace(kGood, "x: 0.7", "x: 0.95"), "robots[1].start.x");  // touches the wall
  expect_error(replace(kGood, "start: {x: [-0.1, 0.1]", "start: {x: [0.9, 1.2]"), "ball.start.x");
  expect_error(replace(kGood, "x: [-0.9, -0.5]", "x: [-0.5, -0.9]"), "robots[0].start.x");
}

TEST(Scenario, FileErrorsNameTheFileAndLine) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string path =
      (dir / ("tacit_scenario_" + std::to_string(::getpid()) + ".yaml")).string();
  {
    std::ofstream out(path);
    out << replace(kGood, "team: yellow", "team: green");
  }
  try {
    Scenario::load(path);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "robots[1].team");
    EXPECT_EQ(e.line(), 22);
    EXPECT_NE(std::string(e.what()).find(path + ":22: robots[1].team"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(Scenario::load(path), ConfigError);  // gone
}

}  // namespace
}  // namespace tacit::sim
