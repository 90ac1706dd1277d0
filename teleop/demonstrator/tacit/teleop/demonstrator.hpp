#pragma once
// The scripted demonstrator: plays the human trainer of sec. III-D for one behaviour. It
// watches the sim's ground truth, reacts to what it saw `reaction_delay_s` ago (a person is
// never instantaneous), steers with imperfect proportional corrections, trembles a little,
// and ends a run (asking the sim for new, varied starts) when the run's goal is reached or
// it has gone on too long. DDS-free: tacit-teleop feeds it truth and sends its commands.

#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tacit/cbr/behavior.hpp"
#include "tacit/field.hpp"
#include "tacit/geometry.hpp"

namespace tacit::teleop {

using cbr::Behavior;  // the behaviours of Table I

// One moment of ground truth, as the trainer sees the field.
struct TruthSnapshot {
  double stamp_s = 0;
  Pose2 trainee;
  Team team = Team::kBlue;
  bool trainee_holds_ball = false;
  Vec2 ball;
  std::vector<Pose2> teammates;
  std::vector<Pose2> opponents;
  std::vector<bool> opponent_holds_ball;
};

struct DemoCommand {
  double forward = 0, strafe = 0, turn = 0;  // [-1, 1]
  int action = 0;                            // 0 none, 1 kick, 2 pass
};

struct DemonstratorParams {
  double reaction_delay_s = 0.2;       // acts on the truth this old (>= 0.15 s, like a person)
  double axis_noise = 0.08;            // std dev of the hand's tremble on each axis
  double turn_gain = 1.2;              // how hard the trainer turns per radian of error
  double max_run_s = 20.0;             // a run that has not reached its goal ends after this
  double parallel_distance_m = 0.6;    // move in parallel: the lateral distance trained
  double parallel_lead_m = 0.15;       // move in parallel: full ahead until this far ahead of level
  double parallel_side_band_m = 0.15;  // move in parallel: full strafe from this side error
  double parallel_settle_s = 1.0;      // move in parallel: stick left alone this long after a start
  // Move in parallel: cross over to the teammate's other side when this side has less than
  // half the trained distance of room before the wall. Off: the case-base sees no wall, so a
  // crossing (strafing at the teammate from 0.2-0.3 m) is the same input as being too close
  // in the open field, where the trainer steps out; the learnt behaviour then stepped test
  // 1's R1 towards R2 (crossing cases kept by the review, e.g. R2 0.19 m behind, 0.16 m
  // right: strafe -1).
  bool parallel_crosses_over = false;
  double sideline_y_m = 0.55;  // go sideline: the corridor's distance from the centre line
  // Go sideline: each stick axis on its own (full sideways from sideline_side_band_m off the
  // corridor) rather than along the unit vector to a point 0.4 m ahead on the corridor line.
  bool sideline_per_axis = true;
  double sideline_side_band_m = 0.15;
  // Avoid object: hands off the stick this long after a start, as for move in parallel and
  // get object: the trainee's pose belief is wrong for about half a second after a new start,
  // so the obstacle it sees then is placed (and remembered, 4 s) in the wrong place, and a
  // command paired with that was what the trainer did for an obstacle elsewhere.
  double avoid_settle_s = 1.0;
  // Get object is driven as a person drives a joystick: the hand's tremble is a slowly
  // wandering offset of the stick (not a fresh jitter every tick), an axis pushed "full" is
  // held against the stick's stop (where the tremble cannot add to it), and the reading
  // goes through the joystick's dead zone (an axis left alone reads 0), as JoystickSource
  // reads a real stick.
  double hand_tremble_time_s = 0.5;  // how slowly the tremble wanders (its correlation time)
  double stick_dead_zone = 0.1;      // JoystickParams::dead_zone_fraction's default
  // Get object: where a run starts, as a trainer places the robot (Fig. 2a). Most runs walk
  // up to the ball from different positions, placed roughly facing it; every
  // turn_run_every-th run is placed close to the ball with it well off to a side, to show
  // the turn on the spot. The trainer takes the sim's new start only when it is such a
  // place (otherwise it asks for another at once; nothing of it is recorded).
  // Get object: hands off the stick this long after a start, as a person who has just placed
  // the robot takes up the joystick; the robot finds itself meanwhile (its pose belief is
  // wrong for a moment after a start, and a ball it sees then is remembered in the wrong
  // place, so what the trainer did would be recorded against where it is not).
  double get_settle_s = 1.0;
  // Get object's smooth stick (get_step_policy false): the turn is full from get_full_turn_deg
  // off; the walk is full up to get_walk_up_to_deg off and nothing from get_walk_none_deg; the
  // sidestep is get_strafe * sin(bearing).
  double get_full_turn_deg = 70, get_walk_up_to_deg = 20, get_walk_none_deg = 75;
  double get_strafe = 0.7;
  // get_step_policy (the default): the trainer of the session before (turn 1.2 per radian of
  // bearing after a dead band, sidestep 0.6 sin(bearing)) walks full while the ball is less
  // than about get_step_walk_deg off and slowly (0.2) beyond, the change spread over
  // get_step_ramp_deg. It turns to the ball and
  // then walks, where the smooth stick above walks in a wide arc: with the ball held, the
  // arc took test 1's R2 to the goal above the centre line, and R1 ended too close or behind.
  bool get_step_policy = true;
  double get_step_walk_deg = 28.65, get_step_ramp_deg = 20;
  bool choose_starts = true;  // false: drive whatever start comes (--play)
  // Walk-ups 0.4-1.2 m from the ball with it up to 40 deg off: with the ball held, get goal
  // starts about 1 m from the goal and 20-40 deg off it (test 1, test 2), and needs the turn
  // there demonstrated, not a walk-straight case from the narrow approach path.
  double walk_start_min_m = 0.4, walk_start_max_m = 1.2;
  double walk_start_bearing_deg = 40;  // placed facing the ball within this
  int turn_run_every = 6;              // 0: never
  double turn_start_min_m = 0.28, turn_start_max_m = 0.4;
  double turn_start_min_bearing_deg = 50, turn_start_max_bearing_deg = 130;
  std::uint64_t seed = 1;
};

class Demonstrator {
 public:
  Demonstrator(Behavior behavior, const FieldModel& field, const DemonstratorParams& params);

  // Feeds the truth of this moment, returns the trainer's command for it.
  DemoCommand command(const TruthSnapshot& now);
  // True when the run's goal is reached (or it went on too long): time for new starts.
  bool run_finished() const { return run_finished_; }
  // A new run began (the sim placed everything anew).
  void start_run(double stamp_s);
  Behavior behavior() const { return behavior_; }
  // Starts the trainer turned down (get object, choose_starts), and runs begun.
  int rejected_starts() const { return rejected_starts_; }
  int runs() const { return runs_; }

 private:
  DemoCommand policy(const TruthSnapshot& seen);
  DemoCommand steer_to(const Pose2& me, Vec2 target, double face_rad, double speed) const;
  // The trainer's turn for a heading error (rad): none inside a dead band, then proportional.
  double turn_for(double heading_error) const;

  Behavior behavior_;
  FieldModel field_;
  DemonstratorParams params_;
  std::mt19937_64 rng_;
  // Get object: the stick a person holds (see DemonstratorParams), read like a joystick.
  DemoCommand joystick_reading(const DemoCommand& intended, double stamp_s);

  std::deque<TruthSnapshot> seen_;  // recent truth, newest last
  double tremble_[3] = {0, 0, 0};   // get object: the hand's offset on each axis
  double tremble_stamp_s_ = -1;     // when it was last moved on (< 0: never)
  // Get object: whether this start is a place the trainer would put the robot for its run.
  bool fits_start(const TruthSnapshot& first) const;
  int runs_ = 0, rejected_starts_ = 0;
  bool turn_run_ = false;  // this run is placed to show the turn on the spot
  double run_started_s_ = 0;
  bool run_finished_ = false;
  int sideline_side_ = 1;     // which sideline this run follows (+1 left, -1 right)
  double parallel_side_ = 1;  // which side of the teammate this run keeps
};

}  // namespace tacit::teleop
