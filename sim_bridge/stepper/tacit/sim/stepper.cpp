#include "tacit/sim/stepper.hpp"

#include <algorithm>

namespace tacit::sim {

Stepper::Stepper(const FieldModel& field, const Scenario& scenario)
    : Stepper(field, scenario, scenario.sensing == SensingMode::kCamera) {}

Stepper::Stepper(const FieldModel& field, const Scenario& scenario, bool camera)
    : world_(field, scenario),
      episode_seed_(scenario.seed),
      frames_(scenario.robots.size()),
      previous_pan_rad_(scenario.robots.size(), 0.0),
      yaw_rate_radps_(scenario.robots.size(), 0.0) {
  if (camera) {
    camera_.emplace(field, CameraModel::ers7(),
                    camera::CameraNoise{scenario.camera.pixel_noise, scenario.camera.exposure_s});
  }
  others_.reserve(scenario.robots.size());
}

void Stepper::reset_episode(std::uint64_t seed) {
  world_.reset_episode(seed);
  episode_seed_ = seed;
  // The head starts its scan at 0 each episode: the first frame's blur must not come from
  // the last frame of the episode before (or of the warm-up, whose length discovery sets).
  std::fill(previous_pan_rad_.begin(), previous_pan_rad_.end(), 0.0);
}

void Stepper::sense() {
  const double period_s = world_.scenario().control_period_s;
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    frames_[i] = world_.sense(i);
    const SensingFrame& f = frames_[i];
    yaw_rate_radps_[i] =
        (f.odometry.theta + wrap_angle(f.head_pan_rad - previous_pan_rad_[i])) / period_s;
    previous_pan_rad_[i] = f.head_pan_rad;
  }
}

bool Stepper::render(std::size_t robot, cv::Mat& out) {
  if (!camera_ || robot >= frames_.size()) return false;
  const auto& robots = world_.scenario().robots;
  others_.clear();
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (j != robot) others_.push_back({world_.robot_pose(j), robots[j].team});
  }
  camera::CameraScene scene;
  scene.viewer = world_.robot_pose(robot);
  scene.head_pan_rad = frames_[robot].head_pan_rad;
  scene.yaw_rate_radps = yaw_rate_radps_[robot];
  scene.others = others_;
  scene.ball = world_.ball_position();
  // The episode's own noise, whatever ran before it: an episode replays alone.
  scene.frame_seed = episode_seed_ + tick() * robots.size() + robot;
  camera_->render(scene, out);
  return true;
}

}  // namespace tacit::sim
