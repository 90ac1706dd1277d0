#pragma once
// What one robot believes about the field: itself, the ball, its teammates and its
// opponents, each with the age of the information. DDS-free; field frame, SI units.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tacit/config.hpp"
#include "tacit/field.hpp"
#include "tacit/geometry.hpp"

namespace tacit::world_model {

// Where a held ball is, ahead of the holder's centre (m): at its nose.
constexpr double kHeldBallAhead_m = 0.19;

struct WorldModelParams {
  double ball_forget_s = 4.0;       // a ball not seen for this long is unknown
  double teammate_timeout_s = 1.0;  // a teammate not heard from for this long is gone
  double opponent_forget_s = 2.0;   // an opponent sighting is dropped after this
  double opponent_merge_m = 0.25;   // sightings closer than this are the same robot
  double own_ball_weight = 0.7;     // own sighting vs a teammate's, when both are fresh
  // Ball velocity from this robot's successive sightings: each new estimate weighs this much
  // against the previous, and sightings further apart than the gap start again from rest.
  double ball_velocity_smoothing = 0.5;
  double ball_velocity_max_gap_s = 0.35;
  static WorldModelParams from_config(const ConfigNode& node);
};

struct ObjectSighting {  // relative to the robot, as its camera reports it
  bool is_ball = false;
  Team team = Team::kBlue;  // robots only
  double bearing_rad = 0;
  double range_m = 0;
};

struct Teammate {
  std::string id;
  Pose2 pose;
  double position_sigma_m = 0;
  bool has_ball = false;
  double stamp_s = 0;  // when its pose was estimated (sim clock)
};

struct Opponent {
  Vec2 position;
  double stamp_s = 0;
};

struct BallBelief {
  Vec2 position;
  double stamp_s = 0;  // when last seen
  bool seen_by_self = false;
  Vec2 velocity{};  // m/s, from own sightings; zero when held or not known
};

class WorldModel {
 public:
  WorldModel(std::string self_id, Team team, const FieldModel& field,
             const WorldModelParams& params);

  // One control period: own pose estimate and what the camera saw.
  void update_self(double now_s, const Pose2& pose, double position_sigma_m, bool holding_ball,
                   const std::vector<ObjectSighting>& sightings);
  // A teammate's shared estimate (and its ball sighting, if any).
  void update_teammate(const Teammate& mate, const std::optional<BallBelief>& its_ball);
  // The teammate's writer went away (liveliness lost).
  void forget_teammate(const std::string& id);

  // Drops stale information (call once per period, after updates).
  void expire(double now_s);

  const std::string& self_id() const { return self_id_; }
  Team team() const { return team_; }
  const Pose2& self_pose() const { return self_pose_; }
  double self_sigma_m() const { return self_sigma_m_; }
  bool holding_ball() const { return holding_ball_; }
  double now_s() const { return now_s_; }
  const std::optional<BallBelief>& ball() const { return ball_; }
  double ball_age_s() const { return ball_ ? now_s_ - ball_->stamp_s : 1e9; }
  const std::vector<Teammate>& teammates() const { return teammates_; }
  const std::vector<Opponent>& opponents() const { return opponents_; }
  const FieldModel& field() const { return field_; }

  // Conveniences used by controllers and triggers.
  bool teammate_has_ball() const;
  const Teammate* nearest_teammate() const;
  std::optional<Vec2> nearest_opponent() const;
  // The known opponent nearest `point` (the first listed of equally near ones), if any.
  const Opponent* nearest_opponent_to(Vec2 point) const;
  // True when no known teammate is closer to the believed ball than this robot.
  bool closest_to_ball() const;

 private:
  std::string self_id_;
  Team team_;
  FieldModel field_;
  WorldModelParams params_;
  double now_s_ = 0;
  Pose2 self_pose_;
  double self_sigma_m_ = 1.0;
  bool holding_ball_ = false;
  std::optional<BallBelief> ball_;
  std::vector<Teammate> teammates_;
  std::vector<Opponent> opponents_;
};

}  // namespace tacit::world_model
