#include "tacit/world_model/world_model.hpp"

#include <algorithm>
#include <limits>

namespace tacit::world_model {

WorldModelParams WorldModelParams::from_config(const ConfigNode& node) {
  node.expect_only({"ball_forget_s", "teammate_timeout_s", "opponent_forget_s", "opponent_merge_m",
                    "own_ball_weight", "ball_velocity_smoothing", "ball_velocity_max_gap_s"});
  WorldModelParams p;
  p.ball_forget_s = node.number_or("ball_forget_s", p.ball_forget_s, 0.1, 60);
  p.teammate_timeout_s = node.number_or("teammate_timeout_s", p.teammate_timeout_s, 0.05, 60);
  p.opponent_forget_s = node.number_or("opponent_forget_s", p.opponent_forget_s, 0.1, 60);
  p.opponent_merge_m = node.number_or("opponent_merge_m", p.opponent_merge_m, 0.0, 2.0);
  p.own_ball_weight = node.number_or("own_ball_weight", p.own_ball_weight, 0.0, 1.0);
  p.ball_velocity_smoothing =
      node.number_or("ball_velocity_smoothing", p.ball_velocity_smoothing, 0.0, 1.0);
  p.ball_velocity_max_gap_s =
      node.number_or("ball_velocity_max_gap_s", p.ball_velocity_max_gap_s, 0.0, 5.0);
  return p;
}

WorldModel::WorldModel(std::string self_id, Team team, const FieldModel& field,
                       const WorldModelParams& params)
    : self_id_(std::move(self_id)), team_(team), field_(field), params_(params) {
  teammates_.reserve(16);
  opponents_.reserve(32);
}

void WorldModel::update_self(double now_s, const Pose2& pose, double position_sigma_m,
                             bool holding_ball, const std::vector<ObjectSighting>& sightings) {
  now_s_ = now_s;
  self_pose_ = pose;
  self_sigma_m_ = position_sigma_m;
  holding_ball_ = holding_ball;
  for (const ObjectSighting& s : sightings) {
    const Vec2 local{s.range_m * std::cos(s.bearing_rad), s.range_m * std::sin(s.bearing_rad)};
    const Vec2 world = pose.to_world(local);
    if (s.is_ball) {
      Vec2 velocity{};
      if (ball_ && ball_->seen_by_self && !holding_ball) {
        const double dt = now_s - ball_->stamp_s;
        if (dt > 0 && dt <= params_.ball_velocity_max_gap_s) {
          const double a = params_.ball_velocity_smoothing;
          velocity = (a / dt) * (world - ball_->position) + (1.0 - a) * ball_->velocity;
        } else if (dt == 0) {
          velocity = ball_->velocity;  // a second sighting in the same period
        }
      }
      ball_ = BallBelief{world, now_s, true, velocity};
      continue;
    }
    if (s.team == team_) continue;  // teammates are known from their own estimates
    auto near = std::find_if(opponents_.begin(), opponents_.end(), [&](const Opponent& o) {
      return (o.position - world).norm() < params_.opponent_merge_m;
    });
    if (near != opponents_.end()) {
      *near = Opponent{world, now_s};
    } else if (opponents_.size() < opponents_.capacity()) {
      opponents_.push_back(Opponent{world, now_s});
    }
  }
}

void WorldModel::update_teammate(const Teammate& mate, const std::optional<BallBelief>& its_ball) {
  if (mate.id == self_id_) return;
  auto it = std::find_if(teammates_.begin(), teammates_.end(),
                         [&](const Teammate& t) { return t.id == mate.id; });
  if (it != teammates_.end()) {
    if (mate.stamp_s < it->stamp_s) return;  // out of order
    *it = mate;
  } else if (teammates_.size() < teammates_.capacity()) {
    teammates_.push_back(mate);
  }
  if (its_ball && (!ball_ || its_ball->stamp_s > ball_->stamp_s)) {
    // A teammate saw it more recently than we did: take its sighting, but keep a bias to
    // our own recent view (our pose error and theirs differ).
    if (ball_ && ball_->seen_by_self && now_s_ - ball_->stamp_s < 0.5) {
      const double w = params_.own_ball_weight;
      ball_->position = w * ball_->position + (1.0 - w) * its_ball->position;
    } else {
      ball_ = BallBelief{its_ball->position, its_ball->stamp_s, false};
    }
  }
}

void WorldModel::forget_teammate(const std::string& id) {
  std::erase_if(teammates_, [&](const Teammate& t) { return t.id == id; });
}

void WorldModel::expire(double now_s) {
  now_s_ = std::max(now_s_, now_s);
  if (ball_ && now_s_ - ball_->stamp_s > params_.ball_forget_s && !holding_ball_) ball_.reset();
  if (holding_ball_) {
    // Held: the ball is at our nose, whatever the camera says.
    ball_ = BallBelief{self_pose_.to_world({kHeldBallAhead_m, 0.0}), now_s_, true};
  }
  std::erase_if(teammates_,
                [&](const Teammate& t) { return now_s_ - t.stamp_s > params_.teammate_timeout_s; });
  std::erase_if(opponents_,
                [&](const Opponent& o) { return now_s_ - o.stamp_s > params_.opponent_forget_s; });
}

bool WorldModel::teammate_has_ball() const {
  return std::any_of(teammates_.begin(), teammates_.end(),
                     [](const Teammate& t) { return t.has_ball; });
}

const Teammate* WorldModel::nearest_teammate() const {
  const Teammate* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Teammate& t : teammates_) {
    const double d = (t.pose.position() - self_pose_.position()).norm();
    if (d < best_d) best_d = d, best = &t;
  }
  return best;
}

std::optional<Vec2> WorldModel::nearest_opponent() const {
  if (const Opponent* o = nearest_opponent_to(self_pose_.position())) return o->position;
  return std::nullopt;
}

const Opponent* WorldModel::nearest_opponent_to(Vec2 point) const {
  const Opponent* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Opponent& o : opponents_) {
    const double d = (o.position - point).norm();
    if (d < best_d) best_d = d, best = &o;
  }
  return best;
}

bool WorldModel::closest_to_ball() const {
  if (!ball_) return false;
  const double mine = (ball_->position - self_pose_.position()).norm();
  return std::none_of(teammates_.begin(), teammates_.end(), [&](const Teammate& t) {
    const double theirs = (ball_->position - t.pose.position()).norm();
    // Ties go to the lexicographically smaller id, so two robots never both go.
    return theirs < mine || (theirs == mine && t.id < self_id_);
  });
}

}  // namespace tacit::world_model
