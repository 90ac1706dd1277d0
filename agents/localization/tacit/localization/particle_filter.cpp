#include "tacit/localization/particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tacit::localization {

namespace {

constexpr float kPiF = 3.14159265358979323846f;
constexpr float kTwoPiF = 2.0f * kPiF;
constexpr float kInvTwoPiF = 1.0f / kTwoPiF;
constexpr float kMinRange = 1e-6f;
// Sightings beyond this (m) are not of this field (and would overflow the float maths);
// odometry increments longer than this (m) are not one control period's motion.
constexpr double kMaxRange = 1000.0;
constexpr double kMaxOdometryStep = 10.0;
// What the per-observation likelihood exp(-chi2 / 2) averages to when the filter is right
// and the sensor model honest (chi2 with two degrees of freedom: E = 1/2). The augmented-MCL
// averages start there, so a filter that has not yet explained its observations injects.
constexpr double kExpectedLikelihood = 0.5;

std::uint64_t splitmix64(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

inline std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// Wraps every element to [-pi, pi) in place (vectorised: no fmod).
template <typename Derived>
void wrap_in_place(Eigen::ArrayBase<Derived>& a) {
  a -= kTwoPiF * ((a + kPiF) * kInvTwoPiF).floor();
}

// 2^-24: turns 24 random bits into a float in [0, 1).
constexpr float kTwoPowMinus24 = 1.0f / 16777216.0f;

}  // namespace

// ---------------------------------------------------------------------------------------
// Parameters

ParticleFilterParams ParticleFilterParams::from_config(const ConfigNode& node) {
  node.expect_only({"num_particles",
                    "odom_trans_sigma_per_m",
                    "odom_rot_sigma_per_rad",
                    "odom_rot_sigma_per_m",
                    "odom_min_trans_sigma_m",
                    "odom_min_rot_sigma_rad",
                    "range_sigma_fraction",
                    "range_sigma_min_m",
                    "bearing_sigma_rad",
                    "alpha_slow",
                    "alpha_fast",
                    "max_injection_fraction",
                    "resample_ess_fraction",
                    "odom_slip_fraction",
                    "odom_slip_min_scale",
                    "odom_slip_contact_m",
                    "odom_slip_wall_m",
                    "confine_to_field",
                    "wall_clearance_m",
                    "ball_in_play_weight",
                    "ball_in_play_margin_m",
                    "ball_radius_m",
                    "seed"});
  ParticleFilterParams p;
  const double n = node.number_or("num_particles", p.num_particles, 10, 100000);
  if (n != std::floor(n)) node.fail("num_particles", "must be a whole number");
  p.num_particles = static_cast<int>(n);
  p.odom_trans_sigma_per_m =
      node.number_or("odom_trans_sigma_per_m", p.odom_trans_sigma_per_m, 0, 1);
  p.odom_rot_sigma_per_rad =
      node.number_or("odom_rot_sigma_per_rad", p.odom_rot_sigma_per_rad, 0, 1);
  p.odom_rot_sigma_per_m = node.number_or("odom_rot_sigma_per_m", p.odom_rot_sigma_per_m, 0, 5);
  p.odom_min_trans_sigma_m =
      node.number_or("odom_min_trans_sigma_m", p.odom_min_trans_sigma_m, 0, 0.5);
  p.odom_min_rot_sigma_rad =
      node.number_or("odom_min_rot_sigma_rad", p.odom_min_rot_sigma_rad, 0, 1);
  p.range_sigma_fraction = node.number_or("range_sigma_fraction", p.range_sigma_fraction, 0, 1);
  p.range_sigma_min_m = node.number_or("range_sigma_min_m", p.range_sigma_min_m, 1e-4, 1);
  p.bearing_sigma_rad = node.number_or("bearing_sigma_rad", p.bearing_sigma_rad, 1e-4, kPi);
  p.alpha_slow = node.number_or("alpha_slow", p.alpha_slow, 0, 1);
  p.alpha_fast = node.number_or("alpha_fast", p.alpha_fast, 0, 1);
  if (p.alpha_slow > p.alpha_fast) {
    node.fail(node.has("alpha_slow") ? "alpha_slow" : "alpha_fast",
              "alpha_slow must not exceed alpha_fast");
  }
  p.max_injection_fraction =
      node.number_or("max_injection_fraction", p.max_injection_fraction, 0, 1);
  p.resample_ess_fraction = node.number_or("resample_ess_fraction", p.resample_ess_fraction, 0, 1);
  p.odom_slip_fraction = node.number_or("odom_slip_fraction", p.odom_slip_fraction, 0, 1);
  p.odom_slip_min_scale = node.number_or("odom_slip_min_scale", p.odom_slip_min_scale, -1, 1);
  p.odom_slip_contact_m = node.number_or("odom_slip_contact_m", p.odom_slip_contact_m, 0, 5);
  p.odom_slip_wall_m = node.number_or("odom_slip_wall_m", p.odom_slip_wall_m, 0, 5);
  p.confine_to_field = node.get_or<bool>("confine_to_field", p.confine_to_field);
  p.wall_clearance_m = node.number_or("wall_clearance_m", p.wall_clearance_m, 0, 0.5);
  p.ball_in_play_weight = node.number_or("ball_in_play_weight", p.ball_in_play_weight, 0, 1);
  p.ball_in_play_margin_m = node.number_or("ball_in_play_margin_m", p.ball_in_play_margin_m, 0, 1);
  p.ball_radius_m = node.number_or("ball_radius_m", p.ball_radius_m, 0, 0.5);
  p.seed = node.get_or<std::uint64_t>("seed", p.seed);
  return p;
}

// ---------------------------------------------------------------------------------------
// Construction and resets

ParticleFilter::ParticleFilter(const FieldModel& field, const ParticleFilterParams& params)
    : field_(field), params_(params) {
  if (params_.num_particles < 1) {
    throw std::invalid_argument("ParticleFilter: num_particles must be at least 1, got " +
                                std::to_string(params_.num_particles));
  }
  if (!(params_.range_sigma_min_m > 0) || !(params_.bearing_sigma_rad > 0)) {
    throw std::invalid_argument("ParticleFilter: sensor sigmas must be positive");
  }
  const Eigen::Index n = params_.num_particles;
  for (Eigen::ArrayXf* a : {&x_, &y_, &theta_, &w_, &log_w_, &cos_, &sin_, &lx_, &ly_, &r_,
                            &loglik_, &nx_, &ny_, &ntheta_, &nlog_w_, &slip_t_, &slip_r_}) {
    a->setZero(n);
  }
  const Eigen::Index pairs = (3 * n + 1) / 2;  // Box-Muller gives two samples per pair
  u1_.setZero(pairs);
  u2_.setZero(pairs);
  normal_.setZero(2 * pairs);

  for (const Landmark& lm : field_.landmarks) {
    if (lm.id < 0) continue;
    const auto id = static_cast<std::size_t>(lm.id);
    if (id >= landmark_known_.size()) {
      landmark_known_.resize(id + 1, 0);
      landmark_x_.resize(id + 1, 0.0f);
      landmark_y_.resize(id + 1, 0.0f);
    }
    landmark_known_[id] = 1;
    landmark_x_[id] = static_cast<float>(lm.position.x);
    landmark_y_[id] = static_cast<float>(lm.position.y);
  }

  std::uint64_t s = params_.seed;
  for (std::uint64_t& word : rng_) word = splitmix64(s);
  reset_uniform();
}

std::uint64_t ParticleFilter::next_random() {
  // xoshiro256+ (Blackman & Vigna): fast, and its top bits are excellent for floats.
  const std::uint64_t result = rng_[0] + rng_[3];
  const std::uint64_t t = rng_[1] << 17;
  rng_[2] ^= rng_[0];
  rng_[3] ^= rng_[1];
  rng_[1] ^= rng_[2];
  rng_[0] ^= rng_[3];
  rng_[2] ^= t;
  rng_[3] = rotl(rng_[3], 45);
  return result;
}

float ParticleFilter::uniform01() {
  return static_cast<float>(next_random() >> 40) * kTwoPowMinus24;
}

void ParticleFilter::fill_normal() {
  const Eigen::Index pairs = u1_.size();
  for (Eigen::Index j = 0; j < pairs; ++j) {
    const std::uint64_t r = next_random();
    // Two 24-bit draws from the upper 48 bits (the lowest bits of xoshiro256+ are weaker).
    u1_[j] = static_cast<float>((r >> 40) + 1) * kTwoPowMinus24;  // (0, 1]: log is finite
    u2_[j] = static_cast<float>((r >> 16) & 0xFFFFFFu) * kTwoPowMinus24;
  }
  u1_ = (-2.0f * u1_.log()).sqrt();
  u2_ *= kTwoPiF;
  normal_.head(pairs) = u1_ * u2_.cos();
  normal_.tail(pairs) = u1_ * u2_.sin();
}

void ParticleFilter::set_uniform_weights() {
  const float n = static_cast<float>(size());
  w_.setConstant(1.0f / n);
  log_w_.setConstant(-std::log(n));
}

void ParticleFilter::reset_uniform() {
  const float hl = static_cast<float>(field_.half_length());
  const float hw = static_cast<float>(field_.half_width());
  for (Eigen::Index i = 0; i < x_.size(); ++i) {
    x_[i] = (2.0f * uniform01() - 1.0f) * hl;
    y_[i] = (2.0f * uniform01() - 1.0f) * hw;
    theta_[i] = (2.0f * uniform01() - 1.0f) * kPiF;
  }
  set_uniform_weights();
  w_slow_ = w_fast_ = kExpectedLikelihood;
}

void ParticleFilter::reset_around(const Pose2& pose, double sigma_xy_m, double sigma_theta_rad) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) {
    reset_uniform();  // a pose we cannot use says nothing: start from ignorance
    return;
  }
  fill_normal();
  const Eigen::Index n = x_.size();
  // Negative or non-finite spreads count as zero.
  const float sxy =
      static_cast<float>(sigma_xy_m > 0 && std::isfinite(sigma_xy_m) ? sigma_xy_m : 0);
  const float sth = static_cast<float>(
      sigma_theta_rad > 0 && std::isfinite(sigma_theta_rad) ? sigma_theta_rad : 0);
  x_ = static_cast<float>(pose.x) + sxy * normal_.head(n);
  y_ = static_cast<float>(pose.y) + sxy * normal_.segment(n, n);
  theta_ = static_cast<float>(wrap_angle(pose.theta)) + sth * normal_.segment(2 * n, n);
  wrap_in_place(theta_);
  set_uniform_weights();
  w_slow_ = w_fast_ = kExpectedLikelihood;
}

// ---------------------------------------------------------------------------------------
// Motion update

void ParticleFilter::predict(const Pose2& odometry_delta, bool may_slip) {
  const double dx = odometry_delta.x, dy = odometry_delta.y;
  if (!std::isfinite(dx) || !std::isfinite(dy) || !std::isfinite(odometry_delta.theta)) return;
  const double trans = std::hypot(dx, dy);
  if (trans > kMaxOdometryStep) return;  // not a control period's motion: garbage
  const double dth = wrap_angle(odometry_delta.theta);
  const float sigma_t = static_cast<float>(
      std::max(params_.odom_min_trans_sigma_m, params_.odom_trans_sigma_per_m * trans));
  const float sigma_r = static_cast<float>(std::max(
      params_.odom_min_rot_sigma_rad,
      params_.odom_rot_sigma_per_rad * std::abs(dth) + params_.odom_rot_sigma_per_m * trans));
  fill_normal();
  const Eigen::Index n = x_.size();
  cos_ = theta_.cos();
  sin_ = theta_.sin();
  // Noisy increment per particle, in its own frame; then composed like Pose2::compose.
  if (may_slip && params_.odom_slip_fraction > 0) {
    // Slipping particles: each takes a random share of this step's motion.
    const float lo = static_cast<float>(params_.odom_slip_min_scale);
    const float p = static_cast<float>(params_.odom_slip_fraction);
    for (Eigen::Index i = 0; i < n; ++i) {
      const bool slips = uniform01() < p;
      slip_t_[i] = slips ? lo + (1.0f - lo) * uniform01() : 1.0f;
      slip_r_[i] = slips ? lo + (1.0f - lo) * uniform01() : 1.0f;
    }
    lx_ = static_cast<float>(dx) * slip_t_ + sigma_t * normal_.head(n);
    ly_ = static_cast<float>(dy) * slip_t_ + sigma_t * normal_.segment(n, n);
    theta_ += static_cast<float>(dth) * slip_r_ + sigma_r * normal_.segment(2 * n, n);
  } else {
    lx_ = static_cast<float>(dx) + sigma_t * normal_.head(n);
    ly_ = static_cast<float>(dy) + sigma_t * normal_.segment(n, n);
    theta_ += static_cast<float>(dth) + sigma_r * normal_.segment(2 * n, n);
  }
  // (cos_, sin_ hold the heading before this step's turn.)
  x_ += cos_ * lx_ - sin_ * ly_;
  y_ += sin_ * lx_ + cos_ * ly_;
  wrap_in_place(theta_);
  if (params_.confine_to_field) confine_to_field();
}

void ParticleFilter::confine_to_field() {
  // A particle the step took into a wall stops at it (keeping the motion along the wall),
  // as the robot does. The goal mouths are open: a centre may go in up to the goal's depth.
  const float m = static_cast<float>(params_.wall_clearance_m);
  const float y_max = static_cast<float>(field_.half_width()) - m;
  const float x_max = static_cast<float>(field_.half_length()) - m;
  const float x_goal = static_cast<float>(field_.half_length() + field_.goal_depth_m) - m;
  const float mouth = static_cast<float>(0.5 * field_.goal_width_m) - m;
  y_ = y_.min(y_max).max(-y_max);
  if (mouth > 0) {
    x_ = (y_.abs() <= mouth).select(x_.min(x_goal).max(-x_goal), x_.min(x_max).max(-x_max));
  } else {
    x_ = x_.min(x_max).max(-x_max);
  }
}

// ---------------------------------------------------------------------------------------
// Measurement update

bool ParticleFilter::usable(const LandmarkObservation& o) const {
  return o.landmark_id >= 0 && static_cast<std::size_t>(o.landmark_id) < landmark_known_.size() &&
         landmark_known_[static_cast<std::size_t>(o.landmark_id)] != 0 &&
         std::isfinite(o.bearing_rad) && o.range_m > 0 && o.range_m <= kMaxRange;
}

int ParticleFilter::log_likelihood(std::span<const LandmarkObservation> observations,
                                   const Eigen::ArrayXf& xs, const Eigen::ArrayXf& ys,
                                   const Eigen::ArrayXf& thetas, Eigen::Index start,
                                   Eigen::Index count, Eigen::ArrayXf& out) {
  const auto x = xs.segment(start, count);
  const auto y = ys.segment(start, count);
  auto c = cos_.segment(start, count);
  auto s = sin_.segment(start, count);
  auto inv_r = r_.segment(start, count);
  auto ll = out.segment(start, count);
  const float inv_var_b =
      static_cast<float>(1.0 / (params_.bearing_sigma_rad * params_.bearing_sigma_rad));
  int used = 0;
  for (const LandmarkObservation& o : observations) {
    if (!usable(o)) continue;
    if (used == 0) {
      c = thetas.segment(start, count).cos();
      s = thetas.segment(start, count).sin();
      ll.setZero();
    }
    ++used;
    const auto id = static_cast<std::size_t>(o.landmark_id);
    const float mx = landmark_x_[id], my = landmark_y_[id];
    const double sigma_r =
        std::max(params_.range_sigma_min_m, params_.range_sigma_fraction * o.range_m);
    const float half_inv_var_r = static_cast<float>(0.5 / (sigma_r * sigma_r));
    const float cb = static_cast<float>(std::cos(o.bearing_rad));
    const float sb = static_cast<float>(std::sin(o.bearing_rad));
    const float range = static_cast<float>(o.range_m);
    // No atan2: the bearing error enters through cos(err) = (d . u) / |d|, d the particle-
    // to-landmark vector and u the observed bearing turned into the world by the particle's
    // heading, u = (cos(theta + b), sin(theta + b)). 2 (1 - cos err) ~ err^2 for small
    // errors and <= 4 for any, so a wild bearing costs a bounded amount.
    const auto dx = mx - x;
    const auto dy = my - y;
    const auto d2 = dx.square() + dy.square();
    inv_r = d2.max(kMinRange * kMinRange).rsqrt();
    const auto cos_err = (dx * (c * cb - s * sb) + dy * (s * cb + c * sb)) * inv_r;
    ll -= half_inv_var_r * (d2 * inv_r - range).square() + inv_var_b * (1.0f - cos_err);
  }
  return used;
}

void ParticleFilter::correct(std::span<const LandmarkObservation> observations) {
  const int n = size();
  if (observations.empty() || n == 0) return;
  const int used = log_likelihood(observations, x_, y_, theta_, 0, n, loglik_);
  if (used == 0) return;

  log_w_ += loglik_;
  const float log_norm = normalise_weights();

  // log_norm = log sum_i w_prev_i L_i: the (weighted) mean likelihood of this scan. The
  // augmented-MCL averages use it per observation so scans with more landmarks compare.
  const double per_obs = std::exp(std::max(-700.0, static_cast<double>(log_norm) / used));
  w_slow_ += params_.alpha_slow * (per_obs - w_slow_);
  w_fast_ += params_.alpha_fast * (per_obs - w_fast_);
  double inject = w_slow_ > 0 ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
  inject = std::min(inject, params_.max_injection_fraction);
  // Stochastic rounding, so small fractions inject now and then rather than never.
  const int num_injected =
      std::min(n, static_cast<int>(inject * n + static_cast<double>(uniform01())));

  if (num_injected > 0 || degenerate()) {
    resample(num_injected, log_norm, observations);
  }
}

void ParticleFilter::resample(int num_injected, float log_mean_likelihood,
                              std::span<const LandmarkObservation> observations) {
  const int n = size();
  const int kept = n - num_injected;
  // Low-variance (systematic) resampling: one random offset, kept equally spaced pointers.
  if (kept > 0) {
    const double step = 1.0 / kept;
    double target = uniform01() * step;
    double cumulative = w_[0];
    int i = 0;
    for (int j = 0; j < kept; ++j) {
      while (target > cumulative && i < n - 1) cumulative += w_[++i];
      nx_[j] = x_[i];
      ny_[j] = y_[i];
      ntheta_[j] = theta_[i];
      nlog_w_[j] = 0.0f;
      target += step;
    }
  }
  // Uniform injections (augmented MCL), weighed by the current scan relative to the mean
  // likelihood: when the filter is right they carry almost no weight and do not drag the
  // estimate; after a kidnap those that agree with the scan weigh as much as the (wrong)
  // cloud, and the next scans let them take over.
  const float hl = static_cast<float>(field_.half_length());
  const float hw = static_cast<float>(field_.half_width());
  for (int j = kept; j < n; ++j) {
    nx_[j] = (2.0f * uniform01() - 1.0f) * hl;
    ny_[j] = (2.0f * uniform01() - 1.0f) * hw;
    ntheta_[j] = (2.0f * uniform01() - 1.0f) * kPiF;
  }
  if (num_injected > 0) {
    // Capped at an ordinary particle's weight: one scan alone (often a single landmark)
    // must not let a random particle outweigh the whole cloud.
    log_likelihood(observations, nx_, ny_, ntheta_, kept, num_injected, nlog_w_);
    auto injected = nlog_w_.segment(kept, num_injected);
    injected = (injected - log_mean_likelihood).min(0.0f);
  }
  x_.swap(nx_);
  y_.swap(ny_);
  theta_.swap(ntheta_);
  log_w_.swap(nlog_w_);
  if (num_injected == 0) {
    set_uniform_weights();
    return;
  }
  normalise_weights();
}

// Posterior log-weights normalised stably (log-sum-exp), w_ = exp(log_w_); returns the log
// of the normaliser.
float ParticleFilter::normalise_weights() {
  const float top = log_w_.maxCoeff();
  w_ = (log_w_ - top).exp();
  const float sum = w_.sum();  // >= 1: the top particle contributes exp(0)
  const float log_norm = top + std::log(sum);
  log_w_ -= log_norm;
  w_ *= 1.0f / sum;
  return log_norm;
}

// The effective sample size is below resample_ess_fraction of the particles.
bool ParticleFilter::degenerate() const {
  const float ess = 1.0f / w_.square().sum();
  return ess < static_cast<float>(params_.resample_ess_fraction * size());
}

// ---------------------------------------------------------------------------------------
// Play goes on: the ball is on the field and not in a goal

void ParticleFilter::constrain_ball(const Vec2& ball, double tolerance_m) {
  const int n = size();
  if (n == 0 || !(params_.ball_in_play_weight < 1.0)) return;
  if (!std::isfinite(ball.x) || !std::isfinite(ball.y) || ball.norm() > kMaxRange) return;
  const double tol = params_.ball_in_play_margin_m + (tolerance_m > 0 ? tolerance_m : 0.0);
  if (!std::isfinite(tol)) return;
  // The ball's centre in the world for every particle (lx_, ly_ as scratch).
  const float bx = static_cast<float>(ball.x), by = static_cast<float>(ball.y);
  cos_ = theta_.cos();
  sin_ = theta_.sin();
  lx_ = (x_ + cos_ * bx - sin_ * by).abs();
  ly_ = (y_ + sin_ * bx + cos_ * by).abs();
  // Allowed: inside the walls, or inside a mouth up to the referee's goal line.
  const float wall_x = static_cast<float>(field_.half_length() + tol);
  const float wall_y = static_cast<float>(field_.half_width() + tol);
  const float goal_x = static_cast<float>(field_.half_length() + params_.ball_radius_m + tol);
  const float mouth = static_cast<float>(0.5 * field_.goal_width_m + tol);
  const auto allowed_x =
      (ly_ <= mouth)
          .select(Eigen::ArrayXf::Constant(n, goal_x), Eigen::ArrayXf::Constant(n, wall_x));
  const auto out = (ly_ > wall_y) || (lx_ > allowed_x);
  // (A weight of 0 counts as e^-80: the particle is dropped at the next resampling.)
  const float penalty =
      static_cast<float>(std::max(-80.0, std::log(std::max(params_.ball_in_play_weight, 1e-300))));
  loglik_ = out.select(Eigen::ArrayXf::Constant(n, penalty), Eigen::ArrayXf::Zero(n));
  if (loglik_.minCoeff() == 0.0f) {
    // Every particle keeps the ball in play: nothing to weigh.
    return;
  }
  if (loglik_.maxCoeff() < 0.0f) return;  // none does: the sighting, not the pose, is off
  log_w_ += loglik_;
  normalise_weights();
  if (degenerate()) resample(0, 0.0f, {});
}

// ---------------------------------------------------------------------------------------
// Estimate

PoseEstimateWithCovariance ParticleFilter::estimate() const {
  PoseEstimateWithCovariance e;
  if (x_.size() == 0) return e;
  const double total = w_.sum();
  const double inv_total = total > 0 ? 1.0 / total : 0.0;
  const double mx = (w_ * x_).sum() * inv_total;
  const double my = (w_ * y_).sum() * inv_total;
  const double mc = (w_ * theta_.cos()).sum();
  const double ms = (w_ * theta_.sin()).sum();
  const double mth = (mc == 0 && ms == 0) ? 0.0 : std::atan2(ms, mc);
  e.pose = {mx, my, wrap_angle(mth)};

  // One pass in double (keeps the matrix positive semi-definite for a tight cloud); the
  // heading residual is wrapped, so a cloud straddling +-pi has a small spread.
  double sxx = 0, syy = 0, stt = 0, sxy = 0, sxt = 0, syt = 0;
  for (Eigen::Index i = 0; i < x_.size(); ++i) {
    const double w = w_[i];
    const double rx = x_[i] - mx, ry = y_[i] - my;
    double rt = theta_[i] - mth;  // both in [-pi, pi]: one turn at most
    if (rt >= kPi) rt -= 2 * kPi;
    if (rt < -kPi) rt += 2 * kPi;
    sxx += w * rx * rx;
    syy += w * ry * ry;
    stt += w * rt * rt;
    sxy += w * rx * ry;
    sxt += w * rx * rt;
    syt += w * ry * rt;
  }
  Eigen::Matrix3d& c = e.covariance;
  c << sxx, sxy, sxt, sxy, syy, syt, sxt, syt, stt;
  c *= inv_total;
  return e;
}

}  // namespace tacit::localization
