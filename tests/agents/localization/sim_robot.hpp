#pragma once
// A small, DDS-free simulated robot for the particle-filter tests and benchmark: a walker
// looping around the field centre, noisy odometry, and landmark sightings from a camera on
// a panning head. Deterministic for a seed.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "tacit/field.hpp"
#include "tacit/geometry.hpp"
#include "tacit/localization/particle_filter.hpp"

namespace tacit::localization::sim {

struct SimRobotConfig {
  double control_period_s = 0.1;
  double speed_mps = 0.25;
  // The loop: a circle about the field centre whose radius breathes, so the robot visits
  // different parts of the field.
  double loop_radius_m = 0.45;
  double loop_radius_swing_m = 0.15;
  double loop_radius_period_s = 40.0;
  double max_turn_rate_rps = 1.5;
  double odom_noise_fraction = 0.05;  // sigma of the odometry error, relative to the motion
  // Systematic odometry error (a "limping" robot): reported translation is scaled by
  // (1 + odom_scale_bias), and the reported heading drifts by this much per metre.
  double odom_scale_bias = 0.0;
  double odom_turn_bias_rad_per_m = 0.0;
  double camera_fov_rad = 56.9 * kPi / 180.0;
  double head_pan_amplitude_rad = 69.0 * kPi / 180.0;
  double head_pan_period_s = 2.0;
  double max_range_m = 3.0;
  double min_range_m = 0.05;
  double range_noise_fraction = 0.05;
  double bearing_noise_rad = 2.0 * kPi / 180.0;
  std::uint64_t seed = 7;

  // A camera that sees every landmark at every step (benchmark of the full update).
  static SimRobotConfig all_landmarks_visible() {
    SimRobotConfig c;
    c.camera_fov_rad = 2.0 * kPi + 0.1;
    c.head_pan_amplitude_rad = 0;
    c.max_range_m = 100.0;
    c.min_range_m = 0;
    return c;
  }
};

struct SimStep {
  Pose2 odometry;  // measured increment, robot frame
  std::vector<LandmarkObservation> observations;
};

class SimRobot {
 public:
  SimRobot(const FieldModel& field, const SimRobotConfig& config,
           Pose2 start = {0.45, 0.0, kPi / 2})
      : field_(field), config_(config), pose_(start), rng_(config.seed) {}

  // Advances one control period: moves the true robot, returns what its sensors say.
  SimStep step() {
    const double dt = config_.control_period_s;
    const Pose2 before = pose_;
    pose_ = pose_.compose(motion(dt));
    t_ += dt;
    SimStep out;
    const Pose2 truth = pose_.relative_to(before);
    const double trans = std::hypot(truth.x, truth.y);
    const double f = config_.odom_noise_fraction;
    const double scale = 1.0 + config_.odom_scale_bias;
    out.odometry = {scale * truth.x + f * trans * gauss(), scale * truth.y + f * trans * gauss(),
                    truth.theta + config_.odom_turn_bias_rad_per_m * trans +
                        f * std::abs(truth.theta) * gauss()};
    observe(out.observations);
    return out;
  }

  // Kidnapping: the robot is carried elsewhere; odometry says nothing.
  void teleport(const Pose2& p) { pose_ = p; }

  const Pose2& pose() const { return pose_; }
  double time() const { return t_; }
  double head_pan() const {
    return config_.head_pan_amplitude_rad * std::sin(2.0 * kPi * t_ / config_.head_pan_period_s);
  }

 private:
  // Unicycle steering onto the (breathing) circle, anticlockwise.
  Pose2 motion(double dt) const {
    const double radius =
        config_.loop_radius_m +
        config_.loop_radius_swing_m * std::sin(2.0 * kPi * t_ / config_.loop_radius_period_s);
    const double r = std::hypot(pose_.x, pose_.y);
    const double phi = std::atan2(pose_.y, pose_.x);
    const double desired = phi + kPi / 2 + std::atan(4.0 * (r - radius));
    const double omega = std::clamp(
        config_.speed_mps / std::max(radius, 0.1) + 3.0 * wrap_angle(desired - pose_.theta),
        -config_.max_turn_rate_rps, config_.max_turn_rate_rps);
    // Exact arc for one period.
    const double dth = omega * dt;
    const double s = config_.speed_mps * dt;
    if (std::abs(dth) < 1e-9) return {s, 0, 0};
    const double rad = s / dth;
    return {rad * std::sin(dth), rad * (1 - std::cos(dth)), dth};
  }

  void observe(std::vector<LandmarkObservation>& out) {
    const double pan = head_pan();
    for (const Landmark& lm : field_.landmarks) {
      const Polar p = polar_from(pose_, lm.position);
      if (p.range > config_.max_range_m || p.range < config_.min_range_m) continue;
      if (std::abs(wrap_angle(p.bearing - pan)) > 0.5 * config_.camera_fov_rad) continue;
      out.push_back({lm.id, p.range * (1.0 + config_.range_noise_fraction * gauss()),
                     wrap_angle(p.bearing + config_.bearing_noise_rad * gauss())});
    }
  }

  double gauss() { return normal_(rng_); }

  FieldModel field_;
  SimRobotConfig config_;
  Pose2 pose_;
  double t_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

inline double position_error(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}
inline double heading_error(const Pose2& a, const Pose2& b) {
  return std::abs(wrap_angle(a.theta - b.theta));
}

// The steady-state accuracy figures of the filter benchmarks: each measured step's estimate
// against the truth, in the units the figures use (cm, degrees).
class AccuracyTally {
 public:
  void clear() {
    errors_m_.clear();
    sum_error_m_ = sum_heading_rad_ = worst_m_ = 0;
  }
  void add(const Pose2& estimate, const Pose2& truth) {
    const double err = position_error(estimate, truth);
    errors_m_.push_back(err);
    sum_error_m_ += err;
    sum_heading_rad_ += heading_error(estimate, truth);
    worst_m_ = std::max(worst_m_, err);
  }
  std::size_t count() const { return errors_m_.size(); }
  double error_cm_mean() const { return 100.0 * sum_error_m_ / n(); }
  double heading_error_deg_mean() const { return 180.0 / kPi * sum_heading_rad_ / n(); }
  double error_cm_max() const { return 100.0 * worst_m_; }
  double error_cm_p95() const {
    std::vector<double> sorted = errors_m_;
    std::sort(sorted.begin(), sorted.end());
    return 100.0 * sorted[sorted.size() * 95 / 100];
  }

 private:
  double n() const { return static_cast<double>(errors_m_.size()); }
  std::vector<double> errors_m_;
  double sum_error_m_ = 0, sum_heading_rad_ = 0, worst_m_ = 0;
};

}  // namespace tacit::localization::sim
