#include "tacit/contract/validate.hpp"

#include <cmath>

#include "tacit/contract/topics.hpp"

namespace tacit::contract {

namespace {
constexpr double kMaxCoordinate = 100.0;  // m; nothing on a 2 x 1.5 m field is further
constexpr double kMaxRange = 100.0;       // m

bool finite(double v) { return std::isfinite(v); }
bool coordinate(double v) { return finite(v) && std::abs(v) <= kMaxCoordinate; }
bool angle(double v) { return finite(v) && std::abs(v) <= 16.0; }  // a few turns at most
bool axis(float v) { return std::isfinite(v) && v >= -1.0f && v <= 1.0f; }
bool pose(const msg::Pose2D& p) {
  return coordinate(p.x()) && coordinate(p.y()) && angle(p.theta());
}
bool team(std::uint8_t t) { return t == msg::TEAM_BLUE || t == msg::TEAM_YELLOW; }
bool action(std::uint8_t a) { return a <= msg::ACTION_PASS; }
bool range(float r) { return std::isfinite(r) && r >= 0.0f && r <= kMaxRange; }
}  // namespace

bool valid_robot_id(std::string_view id) {
  if (id.empty() || id.size() > 16) return false;
  for (char c : id) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

bool is_valid(const msg::RobotSensing& s) {
  if (!valid_robot_id(s.robot_id()) || !finite(s.stamp())) return false;
  const auto& o = s.odom();
  if (!coordinate(o.dx()) || !coordinate(o.dy()) || !angle(o.dtheta())) return false;
  if (!angle(s.head_pan())) return false;
  for (const auto& l : s.landmarks()) {
    if (!angle(l.bearing()) || !range(l.range())) return false;
  }
  for (const auto& d : s.objects()) {
    if (d.kind() > msg::OBJECT_ROBOT || !team(d.team()) || !angle(d.bearing()) ||
        !range(d.range())) {
      return false;
    }
  }
  const auto& im = s.image();
  if (im.width() == 0 || im.height() == 0) return im.width() == 0 && im.data().empty();
  if (im.encoding() != msg::IMAGE_ENCODING_BGR8) return false;
  return im.data().size() == std::size_t{im.width()} * im.height() * 3;
}

bool is_valid(const msg::PoseEstimate& s) {
  if (!valid_robot_id(s.robot_id()) || !team(s.team()) || !finite(s.stamp())) return false;
  if (!pose(s.pose())) return false;
  for (double c : s.covariance()) {
    if (!finite(c)) return false;
  }
  if (s.ball_seen() && (!coordinate(s.ball_x()) || !coordinate(s.ball_y()) ||
                        !std::isfinite(s.ball_age()) || s.ball_age() < 0)) {
    return false;
  }
  return true;
}

bool is_valid(const msg::MotionCommand& s) {
  return valid_robot_id(s.robot_id()) && finite(s.stamp()) && axis(s.forward()) &&
         axis(s.strafe()) && axis(s.turn()) && action(s.action());
}

bool is_valid(const msg::TeleopCommand& s) {
  return valid_robot_id(s.robot_id()) && finite(s.stamp()) && axis(s.forward()) &&
         axis(s.strafe()) && axis(s.turn()) && action(s.action());
}

bool is_valid(const msg::AgentStatus& s) {
  if (!valid_robot_id(s.robot_id()) || !finite(s.stamp())) return false;
  for (const auto& b : s.behaviors()) {
    if (!std::isfinite(b.weight()) || !std::isfinite(b.case_distance())) return false;
  }
  return axis(s.forward()) && axis(s.strafe()) && axis(s.turn()) && action(s.action());
}

bool is_valid(const msg::ParticleCloud& s) {
  if (!valid_robot_id(s.robot_id()) || !finite(s.stamp()) || s.x().size() != s.y().size()) {
    return false;
  }
  for (std::size_t i = 0; i < s.x().size(); ++i) {
    if (!std::isfinite(s.x()[i]) || !std::isfinite(s.y()[i]) || std::abs(s.x()[i]) > 100 ||
        std::abs(s.y()[i]) > 100) {
      return false;
    }
  }
  return true;
}

bool is_valid(const msg::SimTruth& s) {
  if (!finite(s.stamp()) || !pose(s.ball()) || !finite(s.ball_vx()) || !finite(s.ball_vy())) {
    return false;
  }
  for (const auto& r : s.robots()) {
    if (!valid_robot_id(r.robot_id().to_string()) || !team(r.team()) || !pose(r.pose())) {
      return false;
    }
  }
  return true;
}

bool is_valid(const msg::GameState& s) {
  return s.phase() <= msg::PHASE_FINISHED && finite(s.episode_time());
}

bool is_valid(const msg::SimControl& s) { return s.command() <= msg::SIM_SHUTDOWN; }

bool is_valid(const msg::TrainingSample& s) {
  auto object = [](const msg::ObjectBelief& o) {
    return !o.valid() || (coordinate(o.x()) && coordinate(o.y()));
  };
  return valid_robot_id(s.robot_id()) && finite(s.stamp()) && pose(s.pose()) &&
         finite(s.position_sigma()) && object(s.ball()) && std::isfinite(s.ball_age()) &&
         object(s.nearest_teammate()) && object(s.nearest_opponent()) && object(s.own_goal()) &&
         object(s.enemy_goal()) && angle(s.sideline_ref()) && axis(s.forward()) &&
         axis(s.strafe()) && axis(s.turn()) && action(s.action());
}

}  // namespace tacit::contract
