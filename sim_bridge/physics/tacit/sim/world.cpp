// The simulated field on Box2D 2.4: zero gravity, seen from the top.
//
// Model choices (see also world.hpp):
// * Walls are thick static boxes around the 2.0 x 1.5 m field with openings for the two goal
//   mouths; behind each goal line a goal box (mouth width x depth) closed at the back.
// * Robots are dynamic boxes (ERS-7 size and mass). Each robot has a "gait" velocity in its own
//   frame that follows the command with bounded acceleration (full speed in kAccelTime_s). The
//   gait is what the legs believe they do: its integral is the reported odometry. The body is
//   driven at the gait velocity times the systematic bias (speed_scale; turn_bias adds a yaw
//   rate proportional to forward speed, positive = veers left) times per-substep noise
//   (velocity_fraction). Box2D then resolves contacts with walls, robots and the ball, so a
//   blocked or limping robot's odometry drifts from the truth as a real one's does.
// * Holding: a free ball whose centre enters the mouth (up to kMouthDepth_m ahead of the nose,
//   |lateral| < kMouthHalfWidth_m) slowly enough relative to the robot is snapped to the nose and
//   welded to the robot (b2WeldJoint, no collision between the two). Another robot nosing or
//   walking into a held ball just pushes the holder (tested), but the weld is a constraint, not
//   a single body: a holder pressed hard into a robot or a wall can have the ball pulled more
//   than kHoldBreakDistance_m off its nose, and then it lets go and may not re-grab for
//   kRegrabDelay_s (a pinned ERS-7 loses the ball from under its chin too). Kick/pass destroy
//   the weld and launch the ball along the robot heading; the kicker cannot re-grab either.
// * Referee: a goal when the whole ball is past a goal line (centre more than a radius beyond
//   it) inside the mouth. Outcomes stick until the next reset/place.
// * Determinism: every reset rebuilds the b2World from scratch and reseeds every RNG from the
//   episode seed, so same seed + same commands gives bit-identical trajectories.
// * No exceptions and no allocation of our own in tick()/sense() (Box2D's contact and joint
//   pools may grow on first use; they are Box2D's block allocator, not per-tick heap traffic).

#include "tacit/sim/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

namespace tacit::sim {

namespace {

constexpr double kRobotMass_kg = 1.6;
constexpr double kBallRadius_m = 0.04;
constexpr double kBallMass_kg = 0.05;
// Box2D damping: v *= 1 / (1 + h c) per step, so a ball launched at v rolls v / c metres:
// a 1.4 m/s kick rolls 1.25 m on open ground.
constexpr double kBallLinearDamping = 1.12;
constexpr double kBallAngularDamping = 2.0;
constexpr double kBallRestitution = 0.5;
constexpr double kBallRestitutionThreshold_mps = 0.05;
constexpr double kWallThickness_m = 0.10;
constexpr double kAccelTime_s = 0.3;    // gait: standstill to full speed
constexpr double kMouthDepth_m = 0.06;  // ball centre at most this far ahead of the nose
constexpr double kMouthHalfWidth_m = 0.06;
constexpr double kHoldGap_m = 0.005;  // held ball: gap between nose and ball surface
constexpr double kGrabMaxRelSpeed_mps = 0.8;
constexpr double kRegrabDelay_s = 0.5;
constexpr double kHoldBreakDistance_m = 0.10;  // weld pulled this far apart: let go
constexpr double kOccluderRadius_m = 0.09;     // robots hide what is behind them (a disc)
constexpr double kRobotClearance_m = 0.36;     // start placement: min distance between robots
constexpr double kBallClearance_m = 0.25;      // start placement: ball to robot centres
constexpr int kPlacementTries = 200;
constexpr double kCollisionDebounce_s = 0.5;  // see ContactCounter
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

// b2BodyUserData tags.
constexpr std::uintptr_t kTagWall = 1;
constexpr std::uintptr_t kTagBall = 2;
constexpr std::uintptr_t kTagRobot0 = 16;  // robot i is kTagRobot0 + i

double gauss(std::mt19937_64& rng, double sigma) {
  if (!(sigma > 0)) return 0.0;
  return std::normal_distribution<double>(0.0, sigma)(rng);
}

bool chance(std::mt19937_64& rng, double p) {
  if (p >= 1.0) return true;
  if (p <= 0.0) return false;
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p;
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  if (!(hi > lo)) return lo;
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

double approach(double current, double target, double max_step) {
  if (target > current) return std::min(target, current + max_step);
  return std::max(target, current - max_step);
}

double clamp_axis(double v) {
  if (!std::isfinite(v)) return 0.0;
  return std::clamp(v, -1.0, 1.0);
}

// SplitMix64: independent, well-mixed seeds for the per-robot streams.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

b2Vec2 to_b2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
Vec2 from_b2(b2Vec2 v) { return {v.x, v.y}; }

// Counts robot-robot contacts begun. Two robots shoving each other make and break contact
// many times a second; a contact counts only when the pair had been apart for
// kCollisionDebounce_s (or never touched this episode).
class ContactCounter : public b2ContactListener {
 public:
  static constexpr std::size_t kMaxRobots = 16;

  void reset() {
    count = 0;
    now_s = 0;
    for (auto& row : touching) row.fill(0);
    for (auto& row : apart_since_s) row.fill(-1.0);
  }
  void BeginContact(b2Contact* contact) override {
    std::size_t a = 0, b = 0;
    if (!robot_pair(contact, a, b)) return;
    if (touching[a][b]++ > 0) return;
    const double since = apart_since_s[a][b];
    if (since < 0 || now_s - since >= kCollisionDebounce_s) ++count;
  }
  void EndContact(b2Contact* contact) override {
    std::size_t a = 0, b = 0;
    if (!robot_pair(contact, a, b) || touching[a][b] == 0) return;
    if (--touching[a][b] == 0) apart_since_s[a][b] = now_s;
  }

  int count = 0;
  double now_s = 0;  // sim time, set before each Box2D step

 private:
  static bool robot_pair(b2Contact* contact, std::size_t& a, std::size_t& b) {
    const std::uintptr_t ta = contact->GetFixtureA()->GetBody()->GetUserData().pointer;
    const std::uintptr_t tb = contact->GetFixtureB()->GetBody()->GetUserData().pointer;
    if (ta < kTagRobot0 || tb < kTagRobot0) return false;
    a = std::min(ta, tb) - kTagRobot0;
    b = std::max(ta, tb) - kTagRobot0;
    return a < kMaxRobots && b < kMaxRobots;
  }
  std::array<std::array<int, kMaxRobots>, kMaxRobots> touching{};
  std::array<std::array<double, kMaxRobots>, kMaxRobots> apart_since_s{};
};

struct RobotState {
  b2Body* body = nullptr;
  Command command;
  bool action_pending = false;
  double gait_forward = 0, gait_strafe = 0, gait_turn = 0;  // robot frame, m/s and rad/s
  Pose2 odometry;            // ideal (gait) motion since the last sense(), previous frame
  double regrab_wait_s = 0;  // > 0: just kicked, may not grab
  std::mt19937_64 motion_rng;
  std::mt19937_64 sense_rng;
};

}  // namespace

struct World::Impl {
  FieldModel field;
  Scenario scenario;
  std::unique_ptr<b2World> world;
  ContactCounter contacts;
  b2Body* ball = nullptr;
  b2Joint* hold_joint = nullptr;
  int holder = -1;
  std::vector<RobotState> robots;
  std::uint64_t seed = 0;
  std::uint64_t ticks = 0;
  double time_s = 0;
  EpisodeOutcome outcome = EpisodeOutcome::kRunning;

  Impl(const FieldModel& f, const Scenario& s) : field(f), scenario(s), robots(s.robots.size()) {}

  Pose2 pose(std::size_t i) const {
    const b2Body* b = robots[i].body;
    return {b->GetPosition().x, b->GetPosition().y, wrap_angle(b->GetAngle())};
  }
  Vec2 mouth_offset(std::size_t i) const {
    return {0.5 * scenario.robots[i].length_m + kBallRadius_m + kHoldGap_m, 0.0};
  }

  void add_box(b2Body* body, double cx, double cy, double hx, double hy) {
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(hx), static_cast<float>(hy),
                 b2Vec2(static_cast<float>(cx), static_cast<float>(cy)), 0.0f);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.friction = 0.3f;
    fd.restitution = 0.5f;
    body->CreateFixture(&fd);
  }

  void build_walls() {
    b2BodyDef bd;
    bd.type = b2_staticBody;
    bd.userData.pointer = kTagWall;
    b2Body* walls = world->CreateBody(&bd);
    const double L = field.half_length(), W = field.half_width();
    const double g = 0.5 * field.goal_width_m, d = field.goal_depth_m, t = kWallThickness_m;
    for (const double s : {-1.0, 1.0}) {
      // Side wall along y = s W, long enough to close the corners of the goal boxes.
      add_box(walls, 0.0, s * (W + 0.5 * t), L + d + t, 0.5 * t);
      for (const double e : {-1.0, 1.0}) {
        // End walls beside the goal mouth, at x = e L.
        const double half = 0.5 * (W + t - g);
        add_box(walls, e * (L + 0.5 * t), s * (g + half), 0.5 * t, half);
        // Goal box side at y = s g, from the goal line to behind the back.
        add_box(walls, e * (L + 0.5 * (d + t)), s * (g + 0.5 * t), 0.5 * (d + t), 0.5 * t);
      }
      // Goal box back at x = s (L + d).
      add_box(walls, s * (L + d + 0.5 * t), 0.0, 0.5 * t, g + t);
    }
  }

  void build(const std::vector<Pose2>& poses, Vec2 ball_position) {
    hold_joint = nullptr;
    ball = nullptr;
    world = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
    world->SetAllowSleeping(false);
    contacts.reset();
    world->SetContactListener(&contacts);
    build_walls();

    for (std::size_t i = 0; i < robots.size(); ++i) {
      const RobotSpec& spec = scenario.robots[i];
      RobotState& r = robots[i];
      b2BodyDef bd;
      bd.type = b2_dynamicBody;
      bd.position = to_b2(poses[i].position());
      bd.angle = static_cast<float>(poses[i].theta);
      bd.userData.pointer = kTagRobot0 + i;
      r.body = world->CreateBody(&bd);
      b2PolygonShape box;
      box.SetAsBox(static_cast<float>(0.5 * spec.length_m), static_cast<float>(0.5 * spec.width_m));
      b2FixtureDef fd;
      fd.shape = &box;
      fd.density = static_cast<float>(kRobotMass_kg / (spec.length_m * spec.width_m));
      fd.friction = 0.3f;
      fd.restitution = 0.1f;
      r.body->CreateFixture(&fd);

      r.command = Command{};
      r.action_pending = false;
      r.gait_forward = r.gait_strafe = r.gait_turn = 0;
      r.odometry = Pose2{};
      r.regrab_wait_s = 0;
      r.motion_rng.seed(mix_seed(seed, 2 * i));
      r.sense_rng.seed(mix_seed(seed, 2 * i + 1));
    }

    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.bullet = true;
    bd.position = to_b2(ball_position);
    bd.linearDamping = static_cast<float>(kBallLinearDamping);
    bd.angularDamping = static_cast<float>(kBallAngularDamping);
    bd.userData.pointer = kTagBall;
    ball = world->CreateBody(&bd);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(kBallRadius_m);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = static_cast<float>(kBallMass_kg / (kPi * kBallRadius_m * kBallRadius_m));
    fd.friction = 0.2f;
    fd.restitution = static_cast<float>(kBallRestitution);
    fd.restitutionThreshold = static_cast<float>(kBallRestitutionThreshold_mps);
    ball->CreateFixture(&fd);

    warm_up_pools();
    holder = -1;
    ticks = 0;
    time_s = 0;
    outcome = EpisodeOutcome::kRunning;
  }

  // Box2D's block allocator grows on first use of each size class. Let that happen here, at
  // reset, rather than in the first tick: a zero-length step creates the initial contacts, and a
  // weld joint made and destroyed seeds the joint pool used by grab(). Neither moves anything.
  void warm_up_pools() {
    world->Step(0.0f, kVelocityIterations, kPositionIterations);
    if (robots.empty()) return;
    b2WeldJointDef jd;
    jd.Initialize(robots[0].body, ball, ball->GetPosition());
    world->DestroyJoint(world->CreateJoint(&jd));
  }

  void grab(std::size_t i) {
    b2Body* body = robots[i].body;
    const Vec2 mouth = pose(i).to_world(mouth_offset(i));
    ball->SetTransform(to_b2(mouth), body->GetAngle());
    ball->SetLinearVelocity(body->GetLinearVelocityFromWorldPoint(to_b2(mouth)));
    ball->SetAngularVelocity(body->GetAngularVelocity());
    b2WeldJointDef jd;
    jd.Initialize(body, ball, to_b2(mouth));
    jd.collideConnected = false;
    hold_joint = world->CreateJoint(&jd);
    holder = static_cast<int>(i);
  }

  void release(double speed_mps) {
    if (holder < 0) return;
    RobotState& r = robots[static_cast<std::size_t>(holder)];
    world->DestroyJoint(hold_joint);
    hold_joint = nullptr;
    const float a = r.body->GetAngle();
    const float v = static_cast<float>(speed_mps);
    ball->SetLinearVelocity(b2Vec2(v * std::cos(a), v * std::sin(a)));
    ball->SetAngularVelocity(0.0f);
    r.regrab_wait_s = kRegrabDelay_s;
    holder = -1;
  }

  void apply_actions() {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      RobotState& r = robots[i];
      if (!r.action_pending) continue;
      r.action_pending = false;
      if (holder != static_cast<int>(i)) continue;  // kicking thin air does nothing
      if (r.command.action == Action::kKick) release(scenario.ball_kick_speed_mps);
      if (r.command.action == Action::kPass) release(scenario.ball_pass_speed_mps);
    }
  }

  void drive(std::size_t i, double dt) {
    const RobotSpec& spec = scenario.robots[i];
    RobotState& r = robots[i];
    r.gait_forward = approach(r.gait_forward, r.command.forward * spec.max_forward_mps,
                              spec.max_forward_mps / kAccelTime_s * dt);
    r.gait_strafe = approach(r.gait_strafe, r.command.strafe * spec.max_strafe_mps,
                             spec.max_strafe_mps / kAccelTime_s * dt);
    r.gait_turn = approach(r.gait_turn, r.command.turn * spec.max_turn_radps,
                           spec.max_turn_radps / kAccelTime_s * dt);
    // What the legs believe: the ideal gait, integrated.
    r.odometry = r.odometry.compose({r.gait_forward * dt, r.gait_strafe * dt, r.gait_turn * dt});

    // What the body does: biased and noisy.
    const RobotNoise& n = spec.noise;
    const double f =
        r.gait_forward * n.speed_scale * (1.0 + gauss(r.motion_rng, n.velocity_fraction));
    const double s =
        r.gait_strafe * n.speed_scale * (1.0 + gauss(r.motion_rng, n.velocity_fraction));
    const double w =
        r.gait_turn * n.speed_scale * (1.0 + gauss(r.motion_rng, n.velocity_fraction)) +
        n.turn_bias_rad_per_m * f;
    const double a = r.body->GetAngle();
    const double c = std::cos(a), sn = std::sin(a);
    r.body->SetLinearVelocity(
        b2Vec2(static_cast<float>(c * f - sn * s), static_cast<float>(sn * f + c * s)));
    r.body->SetAngularVelocity(static_cast<float>(w));
  }

  void check_hold() {
    if (holder >= 0) {
      const auto h = static_cast<std::size_t>(holder);
      const Vec2 mouth = pose(h).to_world(mouth_offset(h));
      if ((from_b2(ball->GetPosition()) - mouth).norm() > kHoldBreakDistance_m) {
        world->DestroyJoint(hold_joint);
        hold_joint = nullptr;
        holder = -1;
        robots[h].regrab_wait_s = kRegrabDelay_s;
      }
      return;
    }
    const Vec2 b = from_b2(ball->GetPosition());
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (robots[i].regrab_wait_s > 0) continue;
      const Vec2 local = pose(i).to_local(b);
      const double ahead = local.x - 0.5 * scenario.robots[i].length_m;
      if (ahead < 0 || ahead > kMouthDepth_m || std::abs(local.y) >= kMouthHalfWidth_m) continue;
      const b2Vec2 rel =
          ball->GetLinearVelocity() - robots[i].body->GetLinearVelocityFromWorldPoint(to_b2(b));
      if (rel.Length() >= kGrabMaxRelSpeed_mps) continue;
      grab(i);
      return;
    }
  }

  void referee_goal() {
    const Vec2 b = from_b2(ball->GetPosition());
    if (std::abs(b.y) > 0.5 * field.goal_width_m) return;
    if (std::abs(b.x) < field.half_length() + kBallRadius_m) return;
    const Team defender = b.x > 0 ? Team::kYellow : Team::kBlue;  // blue defends -x
    outcome = defender == opponent(scenario.attacking_team) ? EpisodeOutcome::kGoalFor
                                                            : EpisodeOutcome::kGoalAgainst;
  }

  // Is the view from `from` to `to` blocked by a robot other than `skip_a`/`skip_b`?
  bool occluded(Vec2 from, Vec2 to, std::size_t skip_a, std::size_t skip_b) const {
    const Vec2 d = to - from;
    const double len2 = d.x * d.x + d.y * d.y;
    if (len2 <= 0) return false;
    for (std::size_t k = 0; k < robots.size(); ++k) {
      if (k == skip_a || k == skip_b) continue;
      const Vec2 c = from_b2(robots[k].body->GetPosition());
      const Vec2 rel = c - from;
      const double t = (rel.x * d.x + rel.y * d.y) / len2;
      if (t <= 0 || t >= 1) continue;
      const Vec2 closest = from + t * d;
      if ((c - closest).norm() < kOccluderRadius_m) return true;
    }
    return false;
  }
};

World::World(const FieldModel& field, const Scenario& scenario)
    : impl_(std::make_unique<Impl>(field, scenario)) {
  reset_episode(scenario.seed);
}

World::~World() = default;

void World::reset_episode(std::uint64_t seed) {
  Impl& m = *impl_;
  m.seed = seed;
  std::mt19937_64 rng(seed);
  std::vector<Pose2> poses(m.robots.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const StartRegion& r = m.scenario.robots[i].start;
    for (int attempt = 0; attempt < kPlacementTries; ++attempt) {
      poses[i] = {uniform(rng, r.x_min_m, r.x_max_m), uniform(rng, r.y_min_m, r.y_max_m),
                  wrap_angle(uniform(rng, r.theta_min_rad, r.theta_max_rad))};
      bool clear = true;
      for (std::size_t j = 0; j < i; ++j) {
        if ((poses[i].position() - poses[j].position()).norm() < kRobotClearance_m) clear = false;
      }
      if (clear) break;
    }
  }
  const StartRegion& br = m.scenario.ball_start;
  Vec2 ball;
  for (int attempt = 0; attempt < kPlacementTries; ++attempt) {
    ball = {uniform(rng, br.x_min_m, br.x_max_m), uniform(rng, br.y_min_m, br.y_max_m)};
    bool clear = true;
    for (const Pose2& p : poses) {
      if ((ball - p.position()).norm() < kBallClearance_m) clear = false;
    }
    if (clear) break;
  }
  m.build(poses, ball);
}

void World::place(const std::vector<Pose2>& robot_poses, Vec2 ball) {
  Impl& m = *impl_;
  std::vector<Pose2> poses(m.robots.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    poses[i] = i < robot_poses.size() ? robot_poses[i] : m.pose(i);
  }
  m.build(poses, ball);
}

void World::set_command(std::size_t robot, const Command& command) {
  if (robot >= impl_->robots.size()) return;
  RobotState& r = impl_->robots[robot];
  r.command.forward = clamp_axis(command.forward);
  r.command.strafe = clamp_axis(command.strafe);
  r.command.turn = clamp_axis(command.turn);
  r.command.action = command.action;
  r.action_pending = command.action == Action::kKick || command.action == Action::kPass;
}

void World::halt(std::size_t robot) {
  if (robot >= impl_->robots.size()) return;
  set_command(robot, Command{});
  RobotState& r = impl_->robots[robot];
  r.gait_forward = r.gait_strafe = r.gait_turn = 0;
}

EpisodeOutcome World::tick() {
  Impl& m = *impl_;
  const int substeps = std::max(1, m.scenario.physics_substeps);
  const double dt = m.scenario.control_period_s / substeps;
  m.apply_actions();
  for (int k = 0; k < substeps; ++k) {
    m.contacts.now_s = m.time_s + k * dt;
    for (std::size_t i = 0; i < m.robots.size(); ++i) m.drive(i, dt);
    m.world->Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);
    for (RobotState& r : m.robots) r.regrab_wait_s = std::max(0.0, r.regrab_wait_s - dt);
    m.check_hold();
    if (m.outcome == EpisodeOutcome::kRunning) m.referee_goal();
  }
  ++m.ticks;
  m.time_s = static_cast<double>(m.ticks) * m.scenario.control_period_s;
  const double attack_dir = m.scenario.attacking_team == Team::kBlue ? 1.0 : -1.0;
  if (m.outcome == EpisodeOutcome::kRunning && m.scenario.objective == Objective::kPassObstacle) {
    if (m.contacts.count > 0) m.outcome = EpisodeOutcome::kFailed;
    for (std::size_t i = 0; i < m.robots.size() && m.outcome == EpisodeOutcome::kRunning; ++i) {
      if (m.scenario.robots[i].team != m.scenario.attacking_team) continue;
      bool past_all = true;
      for (std::size_t j = 0; j < m.robots.size(); ++j) {
        if (m.scenario.robots[j].team == m.scenario.attacking_team) continue;
        past_all &= attack_dir * (m.pose(i).x - m.pose(j).x) > m.scenario.pass_margin_m;
      }
      if (past_all) m.outcome = EpisodeOutcome::kGoalFor;
    }
  }
  if (m.outcome == EpisodeOutcome::kRunning && m.scenario.objective == Objective::kReachSideline) {
    for (std::size_t i = 0; i < m.robots.size(); ++i) {
      if (m.scenario.robots[i].team != m.scenario.attacking_team) continue;
      const Pose2 p = m.pose(i);
      if (std::abs(p.y) >= m.scenario.corridor_min_y_m &&
          std::abs(p.y) <= m.scenario.corridor_max_y_m &&
          attack_dir * p.x >= m.scenario.corridor_goal_x_m) {
        m.outcome = EpisodeOutcome::kGoalFor;
      }
    }
  }
  if (m.outcome == EpisodeOutcome::kRunning && m.scenario.objective == Objective::kReachBall) {
    const Vec2 b = from_b2(m.ball->GetPosition());
    for (std::size_t i = 0; i < m.robots.size(); ++i) {
      if (m.scenario.robots[i].team != m.scenario.attacking_team) continue;
      if (m.holder == static_cast<int>(i) ||
          (m.pose(i).position() - b).norm() < m.scenario.reach_ball_m) {
        m.outcome = EpisodeOutcome::kGoalFor;  // the objective, reached
      }
    }
  }
  if (m.outcome == EpisodeOutcome::kRunning && m.time_s >= m.scenario.episode_timeout_s - 1e-9) {
    m.outcome = EpisodeOutcome::kTimeout;
  }
  return m.outcome;
}

SensingFrame World::sense(std::size_t robot) {
  SensingFrame f;
  Impl& m = *impl_;
  if (robot >= m.robots.size()) return f;
  RobotState& r = m.robots[robot];
  const RobotSpec& spec = m.scenario.robots[robot];
  const RobotNoise& n = spec.noise;
  std::mt19937_64& rng = r.sense_rng;

  // Odometry: the gait's belief since the last frame, plus noise growing with the motion.
  const Pose2 d = r.odometry;
  r.odometry = Pose2{};
  const double moved = std::hypot(d.x, d.y);
  f.odometry.x = d.x + gauss(rng, n.odometry_fraction * moved);
  f.odometry.y = d.y + gauss(rng, n.odometry_fraction * moved);
  f.odometry.theta =
      wrap_angle(d.theta + gauss(rng, n.odometry_fraction * (std::abs(d.theta) + 0.5 * moved)));

  f.head_pan_rad =
      spec.head_pan_period_s > 0
          ? spec.head_pan_amplitude_rad * std::sin(2.0 * kPi * m.time_s / spec.head_pan_period_s)
          : 0.0;
  f.holding_ball = m.holder == static_cast<int>(robot);

  const Pose2 me = m.pose(robot);
  const std::size_t none = m.robots.size();
  // In view: inside range and the camera's horizontal field of view, not hidden by a robot.
  auto visible = [&](Vec2 target, std::size_t target_robot, Polar& out) {
    out = polar_from(me, target);
    if (out.range > spec.max_view_range_m) return false;
    if (std::abs(wrap_angle(out.bearing - f.head_pan_rad)) > 0.5 * spec.fov_rad) return false;
    if (m.occluded(me.position(), target, robot, target_robot)) return false;
    return chance(rng, n.detection_probability);
  };
  auto noisy = [&](Polar p) {
    p.range = std::max(0.0, p.range * (1.0 + gauss(rng, n.range_fraction)));
    p.bearing = wrap_angle(p.bearing + gauss(rng, n.bearing_rad));
    return p;
  };

  for (const Landmark& lm : m.field.landmarks) {
    if (f.landmark_count >= kMaxSeen) break;
    Polar p;
    if (!visible(lm.position, none, p)) continue;
    p = noisy(p);
    f.landmarks[f.landmark_count++] = {lm.id, p.bearing, p.range};
  }

  const Vec2 ball = from_b2(m.ball->GetPosition());
  if (f.holding_ball) {
    f.objects[f.object_count++] = {ObjectKind::kBall, spec.team, 0.0,
                                   (ball - me.position()).norm()};
  } else {
    Polar p;
    if (visible(ball, none, p)) {
      p = noisy(p);
      f.objects[f.object_count++] = {ObjectKind::kBall, spec.team, p.bearing, p.range};
    }
  }
  for (std::size_t j = 0; j < m.robots.size(); ++j) {
    if (j == robot || f.object_count >= kMaxSeen) continue;
    Polar p;
    if (!visible(m.pose(j).position(), j, p)) continue;
    p = noisy(p);
    f.objects[f.object_count++] = {ObjectKind::kRobot, m.scenario.robots[j].team, p.bearing,
                                   p.range};
  }
  return f;
}

std::size_t World::robot_count() const { return impl_->robots.size(); }

Pose2 World::robot_pose(std::size_t robot) const {
  if (robot >= impl_->robots.size()) return {};
  return impl_->pose(robot);
}

Vec2 World::ball_position() const { return from_b2(impl_->ball->GetPosition()); }
Vec2 World::ball_velocity() const { return from_b2(impl_->ball->GetLinearVelocity()); }
int World::ball_holder() const { return impl_->holder; }
double World::episode_time_s() const { return impl_->time_s; }
std::uint64_t World::tick_count() const { return impl_->ticks; }
int World::collisions() const { return impl_->contacts.count; }
EpisodeOutcome World::outcome() const { return impl_->outcome; }
const Scenario& World::scenario() const { return impl_->scenario; }
const FieldModel& World::field() const { return impl_->field; }

}  // namespace tacit::sim
