#include "tacit/teleop/demonstrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tacit::teleop {

namespace {
double clamp1(double v) { return std::clamp(v, -1.0, 1.0); }

const Pose2* nearest(const std::vector<Pose2>& robots, Vec2 from) {
  const Pose2* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Pose2& r : robots) {
    const double d = (r.position() - from).norm();
    if (d < best_d) best_d = d, best = &r;
  }
  return best;
}
}  // namespace

Demonstrator::Demonstrator(Behavior behavior, const FieldModel& field,
                           const DemonstratorParams& params)
    : behavior_(behavior), field_(field), params_(params), rng_(params.seed) {}

void Demonstrator::start_run(double stamp_s) {
  seen_.clear();
  run_started_s_ = stamp_s;
  run_finished_ = false;
  turn_run_ = params_.turn_run_every > 0 && (runs_ + 1) % params_.turn_run_every == 0;
  std::bernoulli_distribution coin(0.5);
  sideline_side_ = coin(rng_) ? 1 : -1;
  parallel_side_ = coin(rng_) ? 1.0 : -1.0;
}

bool Demonstrator::fits_start(const TruthSnapshot& first) const {
  const Polar to_ball = polar_from(first.trainee, first.ball);
  const double off_deg = std::abs(to_ball.bearing) * 180.0 / kPi;
  if (turn_run_) {
    return to_ball.range >= params_.turn_start_min_m && to_ball.range <= params_.turn_start_max_m &&
           off_deg >= params_.turn_start_min_bearing_deg &&
           off_deg <= params_.turn_start_max_bearing_deg;
  }
  return to_ball.range >= params_.walk_start_min_m && to_ball.range <= params_.walk_start_max_m &&
         off_deg <= params_.walk_start_bearing_deg;
}

DemoCommand Demonstrator::command(const TruthSnapshot& now) {
  if (seen_.empty()) {
    run_started_s_ = now.stamp_s;
    if (behavior_ == Behavior::kGetObject && params_.choose_starts && !run_finished_) {
      if (!fits_start(now)) {
        ++rejected_starts_;
        run_finished_ = true;  // not a place for this run: another start, at once
        return {};
      }
      ++runs_;  // the plan (walk up, or turn on the spot) moves on only once a start is taken
    }
  }
  seen_.push_back(now);
  // React to what was seen reaction_delay_s ago.
  while (seen_.size() > 1 && seen_[1].stamp_s <= now.stamp_s - params_.reaction_delay_s) {
    seen_.pop_front();
  }
  // Move in parallel: hands off the stick until the teammate has found itself. Its pose is
  // the one its own filter shares, which wanders for about a second after a new start; what
  // the trainer does meanwhile (from the truth) would be recorded against that wrong pose.
  if (behavior_ == Behavior::kMoveInParallel &&
      now.stamp_s - run_started_s_ < params_.parallel_settle_s) {
    return {};
  }
  if (behavior_ == Behavior::kGetObject && now.stamp_s - run_started_s_ < params_.get_settle_s) {
    return {};
  }
  if (behavior_ == Behavior::kAvoidObject &&
      now.stamp_s - run_started_s_ < params_.avoid_settle_s) {
    return {};
  }
  DemoCommand c = policy(seen_.front());
  if (behavior_ == Behavior::kGetObject) {
    c = joystick_reading(c, now.stamp_s);
    if (now.stamp_s - run_started_s_ > params_.max_run_s) run_finished_ = true;
    return c;
  }
  std::normal_distribution<double> tremble(0.0, params_.axis_noise);
  c.forward = clamp1(c.forward + tremble(rng_));
  c.strafe = clamp1(c.strafe + tremble(rng_));
  c.turn = clamp1(c.turn + tremble(rng_));
  if (now.stamp_s - run_started_s_ > params_.max_run_s) run_finished_ = true;
  return c;
}

DemoCommand Demonstrator::joystick_reading(const DemoCommand& intended, double stamp_s) {
  // The tremble wanders (Ornstein-Uhlenbeck, std dev axis_noise, correlation time
  // hand_tremble_time_s): a person's hand drifts off and back, it does not jump every tick.
  const double dt = tremble_stamp_s_ < 0 ? 1e9 : std::max(0.0, stamp_s - tremble_stamp_s_);
  tremble_stamp_s_ = stamp_s;
  const double keep = std::exp(-dt / std::max(1e-6, params_.hand_tremble_time_s));
  std::normal_distribution<double> unit(0.0, 1.0);
  const double intended_axes[3] = {intended.forward, intended.strafe, intended.turn};
  double read[3];
  for (int a = 0; a < 3; ++a) {
    tremble_[a] =
        keep * tremble_[a] + std::sqrt(1.0 - keep * keep) * params_.axis_noise * unit(rng_);
    // The stick stops at full travel; the joystick reads nothing inside its dead zone and
    // rescales the rest (JoystickSource::axis_value).
    const double stick = clamp1(intended_axes[a] + tremble_[a]);
    const double dz = params_.stick_dead_zone;
    read[a] =
        std::abs(stick) <= dz ? 0.0 : std::copysign((std::abs(stick) - dz) / (1.0 - dz), stick);
  }
  DemoCommand c = intended;
  c.forward = read[0];
  c.strafe = read[1];
  c.turn = read[2];
  return c;
}

double Demonstrator::turn_for(double heading_error) const {
  // A person does not correct small errors: a dead band, then a proportional turn.
  return std::abs(heading_error) < 0.08 ? 0.0 : clamp1(params_.turn_gain * heading_error);
}

DemoCommand Demonstrator::steer_to(const Pose2& me, Vec2 target, double face_rad,
                                   double speed) const {
  DemoCommand c;
  const Vec2 local = me.to_local(target);
  const double dist = local.norm();
  const double heading_error = wrap_angle(face_rad - me.theta);
  c.turn = turn_for(heading_error);
  if (dist > 0.04) {
    const double scale = speed * std::min(1.0, dist / 0.2);
    c.forward = clamp1(scale * local.x / dist);
    c.strafe = clamp1(scale * local.y / dist);
  }
  return c;
}

DemoCommand Demonstrator::policy(const TruthSnapshot& seen) {
  const Pose2& me = seen.trainee;
  const Vec2 enemy_goal = field_.enemy_goal(seen.team);
  const double theta_ref = enemy_goal.x > 0 ? 0.0 : kPi;
  const double forward_dir = enemy_goal.x > 0 ? 1.0 : -1.0;
  DemoCommand c;
  switch (behavior_) {
    case Behavior::kGetObject: {
      // Walk up to the ball (Fig. 2a), with the stick as a person uses it (the values are
      // where the hand puts the stick; beyond 1 is pushed against the stop, and the
      // joystick's dead zone leaves small errors uncorrected): the further the ball is off to
      // a side, the harder the turn and the less the walk, turning on the spot when it is
      // well off, and sidestepping towards it.
      const Polar to_ball = polar_from(me, seen.ball);
      const double off = std::abs(to_ball.bearing);
      if (params_.get_step_policy) {
        c.turn = turn_for(to_ball.bearing);
        const double ramp = std::max(1e-6, params_.get_step_ramp_deg) * kPi / 180;
        const double mid = params_.get_step_walk_deg * kPi / 180;
        const double u = std::clamp((off - (mid - ramp / 2)) / ramp, 0.0, 1.0);
        c.forward = 1.0 + (0.2 - 1.0) * u;
        c.strafe = clamp1(0.6 * std::sin(to_ball.bearing));
      } else {
        constexpr double kPushed = 1.3;  // "full": held against the stop
        const double full_turn = params_.get_full_turn_deg * kPi / 180;
        const double walk_up_to = params_.get_walk_up_to_deg * kPi / 180;
        const double walk_none = params_.get_walk_none_deg * kPi / 180;
        c.turn = off >= full_turn ? std::copysign(kPushed, to_ball.bearing)
                                  : to_ball.bearing / full_turn;
        c.forward = kPushed * std::clamp((walk_none - off) / (walk_none - walk_up_to), 0.0, 1.0);
        c.strafe = params_.get_strafe * std::sin(to_ball.bearing);  // and sidesteps towards it
      }
      if (seen.trainee_holds_ball || to_ball.range < 0.2) run_finished_ = true;
      break;
    }
    case Behavior::kAvoidObject: {
      // Walk on; step aside from a robot in the way, then walk past it (Fig. 2b). The trainer
      // drives in the robot's frame and leaves the heading alone: avoid object sees only the
      // obstacle's range and bearing (Table I), so what the trainer does must follow from
      // those. A heading correction would depend on the robot's heading, which the case-base
      // cannot see, and so would come back as a random turn.
      // A robot closer than kAhead_m ahead (or beside, down to kBehind_m behind) with less
      // than kClearance_m sideways, centre to centre, is in the way: ERS-7 bodies at any
      // angle clear at 0.27 m, and the robot's belief of where the obstacle is can be
      // 8 cm out. Stepping aside, the trainer goes on only while there is room: more than
      // kStop_m ahead (full room kSlow_m further), or kSide_m sideways (full room at
      // kClearance_m), and then at most at kForward.
      constexpr double kAhead_m = 0.8, kBehind_m = 0.3, kClearance_m = 0.38;
      constexpr double kStop_m = 0.35, kSlow_m = 0.4, kSide_m = 0.28, kForward = 0.6;
      c.forward = 1.0;
      const Pose2* obstacle = nearest(seen.opponents, me.position());
      if (!obstacle) break;
      const Vec2 o = me.to_local(obstacle->position());  // x ahead, y to the left
      const double side = std::abs(o.y);
      if (o.x < kAhead_m && o.x > -kBehind_m && side < kClearance_m) {
        // In the way (or about to be brushed in passing): step away from its side. Going
        // by the gap rather than the bearing, a person keeps stepping until there is room.
        c.strafe = o.y >= 0 ? -1.0 : 1.0;
        const double room =
            std::max((o.x - kStop_m) / kSlow_m, (side - kSide_m) / (kClearance_m - kSide_m));
        c.forward = std::clamp(room, 0.0, 1.0) * kForward;
      }
      if (forward_dir * (me.x - obstacle->x) > 0.35) run_finished_ = true;  // passed it
      break;
    }
    case Behavior::kGoSideline: {
      // Into the corridor along the nearer side line, then along it towards the goal
      // (Fig. 2c).
      const double side = me.y >= 0 ? 1.0 : -1.0;
      const Vec2 target{me.x + forward_dir * 0.4, side * params_.sideline_y_m};
      if (params_.sideline_per_axis) {
        // Each stick axis on its own, as for move in parallel: ahead from where the point
        // 0.4 m up the field lies, sideways from the distance still to go to the corridor
        // (full from sideline_side_band_m), facing up the field.
        const Vec2 local = me.to_local(target);
        c.turn = turn_for(wrap_angle(theta_ref - me.theta));
        c.forward = clamp1(local.x / 0.2);
        c.strafe = clamp1(local.y / params_.sideline_side_band_m);
      } else {
        c = steer_to(me, target, theta_ref, 1.0);
      }
      if (forward_dir * me.x > field_.half_length() - 0.3) run_finished_ = true;
      break;
    }
    case Behavior::kMoveInParallel: {
      // Keep level with the teammate at the trained distance, facing up the field (Fig. 2d).
      // A person keeps to the side of the teammate they are on (the run's first choice
      // only while level with it); short of room before the wall, they stay as far out as it
      // allows (crossing over, parallel_crosses_over, only when that side has too little).
      const Pose2* mate = nearest(seen.teammates, me.position());
      if (!mate) break;
      const double dy = me.y - mate->y;
      if (std::abs(dy) > 0.1) parallel_side_ = dy > 0 ? 1.0 : -1.0;
      // As far out as a body fits (0.1 m from the wall): 0.15 m made the trainer content
      // with 0.45 m beside a teammate walking off-centre, cases the case-base cannot tell from
      // the free field (it sees no wall), and test 1's R1 then ended 0.4 m beside R2.
      const double limit = field_.half_width() - 0.1;
      auto room = [&](double s) {
        return std::abs(std::clamp(mate->y + s * params_.parallel_distance_m, -limit, limit) -
                        mate->y);
      };
      double side = parallel_side_;
      if (params_.parallel_crosses_over && room(side) < 0.5 * params_.parallel_distance_m) {
        side = -side;
      }
      // Short of room, the trainer still pushes out towards the trained distance (the wall
      // holds the robot): a stick left centred there would teach the case-base, which sees
      // no wall, to be content closer than the trained distance in the open field too.
      const Vec2 target{mate->x, mate->y + side * params_.parallel_distance_m};
      // Each stick axis on its own, as a person drives beside a walking teammate: full ahead
      // while level or behind (the teammate walks at full speed too, so anything less falls
      // behind), easing off only once parallel_lead_m ahead of level; and strafe from its own
      // error, so a side correction never costs ground. Steering along the unit vector to
      // the target instead gave up forward speed for every side error and trailed 0.4 m.
      const Vec2 local = me.to_local(target);
      c.turn = turn_for(wrap_angle(theta_ref - me.theta));
      c.forward = clamp1((local.x + params_.parallel_lead_m) / params_.parallel_lead_m);
      c.strafe = clamp1(local.y / params_.parallel_side_band_m);
      break;
    }
    case Behavior::kDefendObject: {
      // Stand between the attacker and our goal, facing the attacker (Fig. 2e), kGuard of the
      // way out from the goal: near the goal the guard point moves little as the attacker
      // moves (the trainer keeps up with it) and a small miss still covers the goal. On the
      // robot's belief, eval_defend_object 50 ep (tests/agents/probe/defend_probe, the trainer
      // driving): 0.4 defended 38 and 42 (seeds 1, 2), 0.3 44 and 47; 0.55 10 and 17.
      constexpr double kGuard = 0.3;
      const Vec2 own_goal = field_.own_goal(seen.team);
      const Pose2* attacker = nearest(seen.opponents, own_goal);
      if (!attacker) break;
      const Vec2 a = attacker->position();
      Vec2 guard = own_goal + kGuard * (a - own_goal);
      guard.x = std::clamp(guard.x, -field_.half_length() + 0.15, field_.half_length() - 0.15);
      // The stick is pushed fully towards the guard point from kFullStick_m off it (steer_to
      // eases off from 0.2 m): a person holds the spot, and pushed back by the attacker they
      // push back at once, where a stick eased off over 0.2 m lost every shoving match and the
      // defender was pushed into its goal mouth. In-process (dagger_probe, 300 s + 4 rounds,
      // training seeds 1-3, eval_defend_object 50 ep seeds 1-2): 0.2 m 231 of 300, 0.1 246,
      // 0.07 262, 0.05 267, 0.03 256.
      constexpr double kFullStick_m = 0.05;
      c = steer_to(me, guard, (a - me.position()).angle(), 1.0);
      const Vec2 local = me.to_local(guard);
      const double dist = local.norm();
      if (dist > 0.04) {
        const double scale = std::min(1.0, dist / kFullStick_m);
        c.forward = clamp1(scale * local.x / dist);
        c.strafe = clamp1(scale * local.y / dist);
      }
      break;
    }
  }
  return c;
}

}  // namespace tacit::teleop
