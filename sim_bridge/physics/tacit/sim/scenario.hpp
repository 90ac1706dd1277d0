#pragma once
// A scenario: which robots play, where episodes start, how the sim runs. Loaded from
// deploy/scenarios/*.yaml; every error names file, line and key (ConfigError).

#include <cstdint>
#include <string>
#include <vector>

#include "tacit/config.hpp"
#include "tacit/field.hpp"

namespace tacit::sim {

enum class ClockMode { kRealTime, kLockstep };
enum class SensingMode { kDetections, kCamera };
// What ends an episode as a success: a goal for the attacking team (the matches), or, to
// evaluate one behaviour alone, one of the attacking team's robots reaching the ball, getting
// past the robot in its way without touching it (a contact fails the episode), or reaching
// the sideline corridor near the enemy goal.
enum class Objective { kScore, kReachBall, kPassObstacle, kReachSideline };

// Axis-aligned box of start poses, sampled uniformly.
struct StartRegion {
  double x_min_m = 0, x_max_m = 0;
  double y_min_m = 0, y_max_m = 0;
  double theta_min_rad = 0, theta_max_rad = 0;
};

// How a robot's body and sensors misbehave. Defaults are an ERS-7 in good shape.
struct RobotNoise {
  double velocity_fraction = 0.05;     // per-step multiplicative noise on executed velocity
  double odometry_fraction = 0.05;     // reported odometry vs. what happened, per unit moved
  double range_fraction = 0.05;        // landmark/object range noise, fraction of range
  double bearing_rad = 0.035;          // landmark/object bearing noise (about 2 deg)
  double detection_probability = 0.9;  // chance an object in the field of view is reported
  double speed_scale = 1.0;            // systematic bias: executed speed / commanded
  double turn_bias_rad_per_m = 0.0;    // systematic bias: a "limping" robot veers
};

// The synthetic camera's sensor (sensing: camera; sim_bridge/camera).
struct CameraSensor {
  double pixel_noise = 3.0;   // grey levels (std dev) added to every channel; 0: none
  double exposure_s = 0.004;  // motion blur: the image smears by turn rate * exposure; 0: none
};

struct RobotSpec {
  std::string id;  // "r1"
  Team team = Team::kBlue;
  std::string config;  // agent config path, resolved to an absolute path
  StartRegion start;
  RobotNoise noise;
  double length_m = 0.30;  // ERS-7 body, nose to tail
  double width_m = 0.18;
  double max_forward_mps = 0.25;  // at command 1.0
  double max_strafe_mps = 0.15;
  double max_turn_radps = 1.6;
  double fov_rad = 0.993;               // 56.9 deg horizontal
  double head_pan_amplitude_rad = 1.2;  // the head scans +-69 deg...
  double head_pan_period_s = 2.0;       // ...with this period
  double max_view_range_m = 3.0;
};

// What tacit-eval measures beside the referee's outcome (the `evaluate:` section), from
// ground truth. The sim itself ignores it.
struct ParallelEvaluation {   // move in parallel: `robot` keeps its distance to `reference`
  std::string robot;          // the robot that moves in parallel
  std::string reference;      // the teammate it keeps level with
  double distance_m = 0.6;    // the trained distance
  double tolerance_m = 0.15;  // in band when |distance - distance_m| <= tolerance_m
};
struct DefendEvaluation {  // defend object: `robot` ends between the attacker and its goal
  std::string robot;
  double tolerance_m = 0.15;  // at most this far from the attacker-goal segment
};
struct Evaluation {
  std::vector<ParallelEvaluation> parallel;
  std::vector<DefendEvaluation> defend;
  bool empty() const { return parallel.empty() && defend.empty(); }
};

// The seed of episode k of a run seeded `run_seed`: reproducible and distinct per episode
// (the sim's own episodes and tacit-eval's both use it).
std::uint64_t episode_seed(std::uint64_t run_seed, std::uint32_t episode);

struct Scenario {
  std::string name;
  std::string file;  // where it was loaded from
  ClockMode clock = ClockMode::kLockstep;
  SensingMode sensing = SensingMode::kDetections;
  CameraSensor camera;
  double control_period_s = 0.1;  // one tick: sensing out, command in
  int physics_substeps = 10;      // Box2D steps per tick
  int episodes = 1;
  double episode_timeout_s = 60.0;  // sim time
  std::uint64_t seed = 1;
  StartRegion ball_start;
  double ball_kick_speed_mps = 1.4;
  double ball_pass_speed_mps = 1.0;
  double command_timeout_s = 0.3;     // a robot stops when its commands are older (real time)
  Team attacking_team = Team::kBlue;  // whose goal ends an episode as a success
  // Lockstep: the warm-up lasts until this many readers of sim/truth have matched (a scripted
  // trainer, deploy/tacit train): a truth is sent once, and a trainer that joins after the
  // first episode's first truth never answers it (its robot waits 10 s for the command and
  // goes on, and the run is not the one it is when the trainer was there in time).
  int truth_readers = 0;
  Objective objective = Objective::kScore;
  bool secure = false;             // DDS Security for every process the launcher starts
  double reach_ball_m = 0.22;      // kReachBall: robot centre to ball centre
  double pass_margin_m = 0.35;     // kPassObstacle: this far beyond the obstacle
  double corridor_min_y_m = 0.40;  // kReachSideline: |y| in [min, max]...
  double corridor_max_y_m = 0.75;
  double corridor_goal_x_m = 0.60;  // ...and this far up the field (towards the enemy goal)
  std::vector<RobotSpec> robots;
  Evaluation evaluate;

  // Loads and validates; relative `config:` paths resolve against deploy/.
  static Scenario load(const std::string& path);
  static Scenario from_config(const ConfigNode& root);
  int robot_index(const std::string& id) const;  // -1 when absent
};

}  // namespace tacit::sim
