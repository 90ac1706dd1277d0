#pragma once
// One robot's mind for one control period, without DDS: the shell hands it what the
// robot sensed and what teammates said, and gets back a command and a pose estimate.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tacit/arbiter/controller.hpp"
#include "tacit/localization/particle_filter.hpp"
#include "tacit/world_model/world_model.hpp"

namespace tacit::agent {

// Corrective demonstration (DAgger; Chernova and Veloso's confidence-based autonomy): in
// training mode the robot drives with its own controller while the trainer watches; the
// trainer's command is what the training log records, and it is what the robot executes
// once it differs from the robot's own by more than `takeover` on some axis (or in the
// action), so the log holds the trainer's answers on the states the learnt behaviour visits.
struct CorrectiveTraining {
  double takeover = 0.3;  // Chebyshev over (forward, strafe, turn), [0, 2]
  // Throws ConfigError naming file, line and key.
  static CorrectiveTraining from_config(const ConfigNode& node);
};

// What a robot in training mode executes: the trainer's command, or with corrective
// training its own while the two agree within the takeover threshold.
struct TrainingChoice {
  arbiter::Decision executed;
  bool trainer_drives = true;
};
TrainingChoice choose_training_command(const arbiter::Decision& own,
                                       const arbiter::Decision& trainer,
                                       const std::optional<CorrectiveTraining>& corrective);

struct AgentConfig {
  std::string file;
  localization::ParticleFilterParams localization;
  world_model::WorldModelParams world_model;
  // One robot per process: the controller (with its sequence state) is this robot's.
  std::shared_ptr<arbiter::Controller> controller;
  // A trainee of a scripted trainer in lockstep: answer no tick of an episode before the
  // trainer's command for it (so a seeded training run is the same run every time).
  bool expect_trainer = false;
  // Training mode corrects the robot's own driving instead of replacing it (config key
  // corrective_training: {takeover: T}); none: the trainer's command always drives.
  std::optional<CorrectiveTraining> corrective;
  // Throws ConfigError naming file, line and key.
  static AgentConfig load(const std::string& path);
  static AgentConfig from_config(const ConfigNode& root);  // the file already read
};

struct Perception {
  double stamp_s = 0;
  Pose2 odometry;  // increment since the previous period, robot frame
  bool holding_ball = false;
  std::vector<localization::LandmarkObservation> landmarks;
  std::vector<world_model::ObjectSighting> objects;
};

class AgentCore {
 public:
  AgentCore(std::string robot_id, Team team, const FieldModel& field, const AgentConfig& config);

  // A new episode: robots were placed anew, so the filter starts from scratch.
  void start_episode(std::uint64_t episode_seed);
  arbiter::Decision step(const Perception& perception);

  world_model::WorldModel& world() { return world_; }
  const world_model::WorldModel& world() const { return world_; }
  const localization::ParticleFilter& filter() const { return filter_; }
  const localization::PoseEstimateWithCovariance& estimate() const { return estimate_; }
  const char* controller_name() const { return config_.controller->name(); }

 private:
  // Whether this period's odometry may be a blocked walker's (localization.odom_slip_*).
  bool contact_plausible() const;
  // Play goes on: the held ball is on the field and not in a goal (localization.ball_in_play_*).
  void constrain_ball(const Perception& perception);

  std::string robot_id_;
  AgentConfig config_;
  localization::ParticleFilter filter_;
  world_model::WorldModel world_;
  localization::PoseEstimateWithCovariance estimate_;
};

}  // namespace tacit::agent
