#pragma once
// One robot's mind for one control period, without DDS: the shell hands it what the
// robot sensed and what teammates said, and gets back a command and a pose estimate.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tacit/arbiter/controller.hpp"
#include "tacit/localization/particle_filter.hpp"
#include "tacit/world_model/world_model.hpp"

namespace tacit::agent {

struct AgentConfig {
  std::string file;
  localization::ParticleFilterParams localization;
  world_model::WorldModelParams world_model;
  // One robot per process: the controller (with its sequence state) is this robot's.
  std::shared_ptr<arbiter::Controller> controller;
  // A trainee of a scripted trainer in lockstep: answer no tick of an episode before the
  // trainer's command for it (so a seeded training run is the same run every time).
  bool expect_trainer = false;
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

  std::string robot_id_;
  AgentConfig config_;
  localization::ParticleFilter filter_;
  world_model::WorldModel world_;
  localization::PoseEstimateWithCovariance estimate_;
};

}  // namespace tacit::agent
