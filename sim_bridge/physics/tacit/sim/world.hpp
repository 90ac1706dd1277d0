#pragma once
// The simulated field on Box2D: walls, goals, ERS-7-sized omnidirectional walkers and a
// ball that can be held, dribbled, kicked and passed. DDS-free; sim_bridge's shell drives
// it one control tick at a time. No exceptions and no allocation in step()/sense().

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "tacit/field.hpp"
#include "tacit/geometry.hpp"
#include "tacit/sim/scenario.hpp"

namespace tacit::sim {

enum class Action : std::uint8_t { kNone = 0, kKick = 1, kPass = 2 };  // = ACTION_* on the wire

// A command as the robot executes it: axes in [-1, 1] (clamped here).
struct Command {
  double forward = 0;
  double strafe = 0;
  double turn = 0;
  Action action = Action::kNone;
};

struct SeenLandmark {
  int landmark_id;
  double bearing_rad;
  double range_m;
};
enum class ObjectKind : std::uint8_t { kBall = 0, kRobot = 1 };  // = OBJECT_* on the wire
struct SeenObject {
  ObjectKind kind;
  Team team;  // robots only
  double bearing_rad;
  double range_m;
};

inline constexpr std::size_t kMaxSeen = 16;

// What one robot's sensors report for one tick (fixed capacity, no allocation).
struct SensingFrame {
  Pose2 odometry;  // increment since the previous frame, robot frame, with noise
  double head_pan_rad = 0;
  bool holding_ball = false;
  std::array<SeenLandmark, kMaxSeen> landmarks{};
  std::size_t landmark_count = 0;
  std::array<SeenObject, kMaxSeen> objects{};
  std::size_t object_count = 0;
};

// kGoalFor is the attacking team's success (a goal, or the scenario's objective reached);
// kFailed ends an objective episode as a failure (e.g. a contact while passing an obstacle).
enum class EpisodeOutcome : std::uint8_t { kRunning, kGoalFor, kGoalAgainst, kTimeout, kFailed };

class World {
 public:
  World(const FieldModel& field, const Scenario& scenario);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // New episode: seeded random starts from the scenario's start regions.
  void reset_episode(std::uint64_t seed);
  // Places everything explicitly (tests).
  void place(const std::vector<Pose2>& robot_poses, Vec2 ball);

  void set_command(std::size_t robot, const Command& command);
  // Stands the robot still at once, gait and all (a robot bridge's stop on stale commands),
  // rather than slowing down as a zero command does.
  void halt(std::size_t robot);
  // Advances one control period (scenario.control_period_s in physics_substeps steps),
  // runs the referee, returns the episode's state after the tick.
  EpisodeOutcome tick();
  // The robot's sensor frame for the tick just simulated (call once per tick per robot).
  SensingFrame sense(std::size_t robot);

  std::size_t robot_count() const;
  Pose2 robot_pose(std::size_t robot) const;
  Vec2 ball_position() const;
  Vec2 ball_velocity() const;
  int ball_holder() const;  // robot index, or -1
  double episode_time_s() const;
  std::uint64_t tick_count() const;  // ticks since the episode started
  int collisions() const;            // robot-robot contacts begun this episode
  EpisodeOutcome outcome() const;
  const Scenario& scenario() const;
  const FieldModel& field() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tacit::sim
