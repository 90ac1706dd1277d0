#pragma once
// Monte Carlo localisation (sec. II): odometry motion model, range/bearing likelihood of
// known landmarks, low-variance resampling, and random injection (augmented MCL) so a
// kidnapped robot recovers. DDS-free; the agent shell feeds it.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "tacit/config.hpp"
#include "tacit/field.hpp"
#include "tacit/geometry.hpp"

namespace tacit::localization {

// Tunables, loaded from the agent's YAML (`localization:` section). Units in the names.
struct ParticleFilterParams {
  int num_particles = 1000;               // particles kept at every step
  double odom_trans_sigma_per_m = 0.20;   // translation noise per metre travelled
  double odom_rot_sigma_per_rad = 0.20;   // rotation noise per radian turned
  double odom_rot_sigma_per_m = 0.20;     // rotation noise (rad) per metre travelled
  double odom_min_trans_sigma_m = 0.01;   // floor per step, keeps the cloud alive
  double odom_min_rot_sigma_rad = 0.015;  // floor per step
  double range_sigma_fraction = 0.10;     // range noise as a fraction of the range
  double range_sigma_min_m = 0.02;        // range noise floor
  double bearing_sigma_rad = 0.06;        // bearing noise
  double alpha_slow = 0.01;               // long-term likelihood average rate (augmented MCL)
  double alpha_fast = 0.3;                // short-term likelihood average rate
  double max_injection_fraction = 0.20;   // at most this share of particles re-drawn per step
  double resample_ess_fraction = 0.5;     // resample when ESS < this * N
  // A walker's odometry is what its legs believe: pushing against a robot or a wall, it
  // reports motion it does not make (or none while it is pushed). This share of the
  // particles takes only a random part of each step's odometry, in [slip_min_scale, 1]
  // (translation and rotation each), so the cloud keeps a hypothesis of being blocked and
  // the landmarks choose.
  // Walking freely the slipping share costs precision (the landmarks alone hold it), so the
  // agent asks for it only while a contact is plausible: a robot believed within
  // odom_slip_contact_m (centre to centre), or a wall within odom_slip_wall_m of the centre
  // (0: always).
  double odom_slip_fraction = 0.0;
  double odom_slip_min_scale = 0.0;
  double odom_slip_contact_m = 0.0;
  double odom_slip_wall_m = 0.2;
  // The walls stop a walker whatever its legs report: after each motion update every particle
  // is held inside the field, its centre at least wall_clearance_m (half the body's width) off
  // a wall, or inside a goal mouth as far as the goal's depth lets it. Without it a robot
  // pressed into a wall or a corner, walking on the spot and seeing no landmark, believes it
  // walks on through the wall (metres off the field after seconds).
  bool confine_to_field = true;
  double wall_clearance_m = 0.09;
  // Play goes on (constrain_ball): while an episode runs the ball is on the field and not in a
  // goal; the referee would have stopped play otherwise. A particle that, with the robot's own
  // ball sighting, puts the ball's centre more than ball_in_play_margin_m (plus the sighting's
  // own uncertainty) through a wall, or further than ball_radius_m (the referee's goal) plus
  // that margin past a goal line inside the mouth, is impossible: its weight is multiplied by
  // ball_in_play_weight (1: off). Meant for a pinned ball holder whose cloud slides along the
  // end wall into the open mouth (odometry of walking that goes nowhere, no landmark in view):
  // there its ball would be in the goal. (Test 2 attackers, 0.05: the holders' error in the
  // goal corners is unchanged, in the open field it is lower; see deploy/agents.)
  double ball_in_play_weight = 1.0;
  double ball_in_play_margin_m = 0.03;
  double ball_radius_m = 0.04;
  std::uint64_t seed = 1;  // RNG seed (runs are reproducible)

  // Reads `node` (every key optional); throws ConfigError naming file, line and key.
  static ParticleFilterParams from_config(const ConfigNode& node);
};

struct LandmarkObservation {
  int landmark_id = 0;  // index into FieldModel::landmarks
  double range_m = 0;   // robot frame
  double bearing_rad = 0;
};

struct PoseEstimateWithCovariance {
  Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // over (x, y, theta)
};

class ParticleFilter {
 public:
  ParticleFilter(const FieldModel& field, const ParticleFilterParams& params);

  // Particles spread uniformly over the field, headings uniform.
  void reset_uniform();
  // Particles around a known pose (a non-finite pose falls back to reset_uniform()).
  void reset_around(const Pose2& pose, double sigma_xy_m, double sigma_theta_rad);

  // Moves every particle by the odometry increment (robot frame) plus noise. Non-finite
  // increments, or ones longer than 10 m, are ignored. With may_slip (and odom_slip_fraction
  // set), that share of the particles takes only a random part of the increment.
  void predict(const Pose2& odometry_delta, bool may_slip = true);
  // Weighs particles by the observations, injects random particles when the likelihood
  // drops (kidnap), and resamples when the weights degenerate. No-op when empty.
  // Observations of unknown landmark ids or non-finite values are ignored.
  void correct(std::span<const LandmarkObservation> observations);

  // Play goes on (ball_in_play_weight < 1): weighs down the particles that put the ball,
  // seen at `ball` (robot frame; a held ball at the nose), outside the field or in a goal,
  // allowing tolerance_m of error in the sighting on top of ball_in_play_margin_m. Resamples
  // when the weights degenerate. No-op when off, empty, or the sighting is not finite.
  void constrain_ball(const Vec2& ball, double tolerance_m = 0.0);

  PoseEstimateWithCovariance estimate() const;

  int size() const { return static_cast<int>(x_.size()); }
  const Eigen::ArrayXf& xs() const { return x_; }
  const Eigen::ArrayXf& ys() const { return y_; }
  const Eigen::ArrayXf& thetas() const { return theta_; }
  const Eigen::ArrayXf& weights() const { return w_; }
  const ParticleFilterParams& params() const { return params_; }

 private:
  // xoshiro256+ state (seeded by splitmix64 from params.seed).
  std::uint64_t next_random();
  float uniform01();  // [0, 1)
  // Fills normal_ with at least 3 * size() standard normal samples (Box-Muller, vectorised).
  void fill_normal();
  bool usable(const LandmarkObservation& o) const;
  // out[start, start + count) = log-likelihood of the usable observations for the particles
  // (xs, ys, thetas)[start, start + count), vectorised; uses cos_, sin_, r_ there.
  // Returns how many observations were usable (out is untouched when none).
  int log_likelihood(std::span<const LandmarkObservation> observations, const Eigen::ArrayXf& xs,
                     const Eigen::ArrayXf& ys, const Eigen::ArrayXf& thetas, Eigen::Index start,
                     Eigen::Index count, Eigen::ArrayXf& out);
  // Low-variance resampling of size() - num_injected particles plus num_injected uniform
  // ones, which are weighed by the current observations relative to the mean likelihood.
  float normalise_weights();  // log-sum-exp over log_w_, sets w_; returns the log normaliser
  bool degenerate() const;    // effective sample size under resample_ess_fraction
  void resample(int num_injected, float log_mean_likelihood,
                std::span<const LandmarkObservation> observations);
  void set_uniform_weights();
  // Holds every particle inside the space a robot centre can occupy (confine_to_field).
  void confine_to_field();

  FieldModel field_;
  ParticleFilterParams params_;
  Eigen::ArrayXf x_, y_, theta_, w_;

  Eigen::ArrayXf log_w_;                        // log of the normalised weights
  Eigen::ArrayXf cos_, sin_;                    // per-particle heading, computed once per step
  Eigen::ArrayXf lx_, ly_, r_, loglik_;         // per-step scratch (r_ holds 1 / range)
  Eigen::ArrayXf u1_, u2_, normal_;             // Box-Muller scratch
  Eigen::ArrayXf slip_t_, slip_r_;              // per-particle odometry scale (slip)
  Eigen::ArrayXf nx_, ny_, ntheta_, nlog_w_;    // resampling targets (swapped in)
  std::vector<float> landmark_x_, landmark_y_;  // indexed by landmark id
  std::vector<char> landmark_known_;
  std::uint64_t rng_[4] = {0, 0, 0, 0};
  double w_slow_ = 0;  // augmented MCL likelihood averages (per observation)
  double w_fast_ = 0;
};

}  // namespace tacit::localization
