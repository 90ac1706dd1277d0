#include "tacit/agent/agent_core.hpp"

#include <algorithm>
#include <cmath>

namespace tacit::agent {

namespace {
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}
}  // namespace

CorrectiveTraining CorrectiveTraining::from_config(const ConfigNode& node) {
  node.expect_only({"takeover"});
  CorrectiveTraining c;
  c.takeover = node.get_or<double>("takeover", c.takeover);
  if (!(c.takeover >= 0 && c.takeover <= 2)) node.fail("takeover", "must be in [0, 2]");
  return c;
}

TrainingChoice choose_training_command(const arbiter::Decision& own,
                                       const arbiter::Decision& trainer,
                                       const std::optional<CorrectiveTraining>& corrective) {
  if (corrective && own.action == trainer.action) {
    const double differ =
        std::max({std::abs(own.forward - trainer.forward), std::abs(own.strafe - trainer.strafe),
                  std::abs(own.turn - trainer.turn)});
    if (differ <= corrective->takeover) return {own, false};
  }
  return {trainer, true};
}

AgentConfig AgentConfig::load(const std::string& path) {
  return from_config(ConfigNode::load_file(path));
}

AgentConfig AgentConfig::from_config(const ConfigNode& root) {
  root.expect_only({"controller", "placeholder", "behavior", "behaviors", "layers",
                    "avoid_collision", "contest_ball_m", "localization", "world_model",
                    "expect_trainer", "corrective_training"});
  AgentConfig c;
  c.file = root.file();
  c.expect_trainer = root.get_or<bool>("expect_trainer", false);
  if (auto n = root.maybe_child("corrective_training")) {
    c.corrective = CorrectiveTraining::from_config(*n);
  }
  c.controller = arbiter::make_controller(root);
  if (auto n = root.maybe_child("localization")) {
    c.localization = localization::ParticleFilterParams::from_config(*n);
  }
  if (auto n = root.maybe_child("world_model")) {
    c.world_model = world_model::WorldModelParams::from_config(*n);
  }
  return c;
}

AgentCore::AgentCore(std::string robot_id, Team team, const FieldModel& field,
                     const AgentConfig& config)
    : robot_id_(robot_id),
      config_(config),
      filter_(field, config.localization),
      world_(std::move(robot_id), team, field, config.world_model) {
  filter_.reset_uniform();
  estimate_ = filter_.estimate();
}

void AgentCore::start_episode(std::uint64_t episode_seed) {
  localization::ParticleFilterParams p = config_.localization;
  // Each robot draws its own stream from the episode's seed: an episode replays alone.
  p.seed = episode_seed ^ fnv1a(robot_id_);
  filter_ = localization::ParticleFilter(world_.field(), p);
  filter_.reset_uniform();
  estimate_ = filter_.estimate();
  world_ =
      world_model::WorldModel(world_.self_id(), world_.team(), world_.field(), config_.world_model);
  config_.controller->reset();
}

bool AgentCore::contact_plausible() const {
  const auto& p = config_.localization;
  if (p.odom_slip_fraction <= 0) return false;
  if (p.odom_slip_contact_m <= 0) return true;
  // From last period's belief: a robot that close, or a wall.
  const Vec2 me = estimate_.pose.position();
  const FieldModel& field = world_.field();
  if (std::abs(me.x) > field.half_length() - p.odom_slip_wall_m ||
      std::abs(me.y) > field.half_width() - p.odom_slip_wall_m) {
    return true;
  }
  for (const auto& o : world_.opponents()) {
    if ((o.position - me).norm() < p.odom_slip_contact_m) return true;
  }
  for (const auto& t : world_.teammates()) {
    if ((t.pose.position() - me).norm() < p.odom_slip_contact_m) return true;
  }
  return false;
}

void AgentCore::constrain_ball(const Perception& perception) {
  // (Off unless localization.ball_in_play_weight < 1: the filter checks.) Held, the ball is at the
  // nose. (A ball seen further off was tried too: its sighting's error needs a tolerance that
  // leaves the constraint little to exclude; no gain measured.)
  if (perception.holding_ball) filter_.constrain_ball({world_model::kHeldBallAhead_m, 0.0});
}

arbiter::Decision AgentCore::step(const Perception& perception) {
  filter_.predict(perception.odometry, contact_plausible());
  filter_.correct(perception.landmarks);
  constrain_ball(perception);
  estimate_ = filter_.estimate();
  const double sigma =
      std::sqrt(std::max(0.0, estimate_.covariance(0, 0) + estimate_.covariance(1, 1)));
  world_.update_self(perception.stamp_s, estimate_.pose, sigma, perception.holding_ball,
                     perception.objects);
  world_.expire(perception.stamp_s);
  return config_.controller->decide(world_);
}

}  // namespace tacit::agent
