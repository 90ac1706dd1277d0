#pragma once
// Steps the simulated field one control tick at a time, for the sim bridge's shell and for
// in-process runs alike (DDS-free): an episode from a seed, every robot's sensing for the
// tick (the sim's ready-made detections and, with a camera, the image it sees), the team's
// commands applied together, physics and referee, the outcome. One tick is sense(), then a
// command for each robot, then step(). No exceptions and no allocation per tick.

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "tacit/camera/renderer.hpp"
#include "tacit/field.hpp"
#include "tacit/sim/scenario.hpp"
#include "tacit/sim/world.hpp"

namespace tacit::sim {

class Stepper {
 public:
  // With `camera`, render() draws what each robot's camera sees (ERS-7 camera, the
  // scenario's pixel noise and exposure). The first form has one when the scenario's
  // sensing is camera.
  Stepper(const FieldModel& field, const Scenario& scenario);
  Stepper(const FieldModel& field, const Scenario& scenario, bool camera);

  // A new episode: the world's seeded random starts, and the camera's noise of every frame
  // from the seed and the tick alone. The camera's turn rate of the first frame is measured
  // from the last frame sensed before the reset (the sim bridge always did so).
  void reset_episode(std::uint64_t seed);

  // Senses every robot for the coming tick: once per tick, before step().
  void sense();
  // Robot `robot`'s frame from the last sense().
  const SensingFrame& frame(std::size_t robot) const { return frames_[robot]; }
  // What robot `robot`'s camera sees at the last sense(), drawn into `out` (re-allocated only
  // when its size or type differs, so it may wrap a buffer of the camera's size). False,
  // and `out` untouched, without a camera or for no such robot.
  bool render(std::size_t robot, cv::Mat& out);

  void set_command(std::size_t robot, const Command& command) {
    world_.set_command(robot, command);
  }
  // Stands the robot still at once (a robot bridge's stop on stale commands).
  void halt(std::size_t robot) { world_.halt(robot); }
  // Advances the world one control period with the commands set; the episode's state after.
  EpisodeOutcome step() { return world_.tick(); }

  // One lockstep tick in process: senses every robot, sets `decide(robot, frame)`'s command
  // for each in robot order, and steps.
  template <class Decide>
  EpisodeOutcome step(Decide&& decide) {
    sense();
    for (std::size_t i = 0; i < frames_.size(); ++i) set_command(i, decide(i, frames_[i]));
    return step();
  }

  // Ticks since the episode started, and their sim time: the stamp of the frames sensed now.
  std::uint64_t tick() const { return world_.tick_count(); }
  double stamp_s() const { return world_.episode_time_s(); }
  std::uint64_t episode_seed() const { return episode_seed_; }
  std::size_t robot_count() const { return frames_.size(); }
  bool has_camera() const { return camera_.has_value(); }
  // The camera's model (its image size); null without a camera.
  const CameraModel* camera_model() const { return camera_ ? &camera_->camera() : nullptr; }
  const World& world() const { return world_; }

 private:
  World world_;
  std::uint64_t episode_seed_ = 0;
  std::vector<SensingFrame> frames_;
  std::optional<camera::CameraRenderer> camera_;
  std::vector<double> previous_pan_rad_;  // each robot's head pan at the frame before
  std::vector<double> yaw_rate_radps_;    // each camera's turn rate (body + head) this frame
  std::vector<camera::SceneRobot> others_;
};

}  // namespace tacit::sim
