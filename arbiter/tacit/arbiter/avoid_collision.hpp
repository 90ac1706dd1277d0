#pragma once
// Avoid collision, the analytical emergency behaviour (sec. III-A, IV): when a robot is
// about to be hit in the direction of motion, stop going towards it (the motion's component
// towards that robot is removed, so the robot slides past instead of standing in front of it
// for ever: the paper's plain stop deadlocks against a defender that stands still); holding
// the ball, turn to the nearest teammate and pass to it. It takes control from everything
// else while triggered. Holding the ball, a wall can be what it is about to hit too
// (wall_clearance_m): pass, or back off it.

#include <optional>

#include "tacit/arbiter/ball_contest.hpp"
#include "tacit/arbiter/decision.hpp"
#include "tacit/config.hpp"
#include "tacit/world_model/world_model.hpp"

namespace tacit::arbiter {

struct AvoidCollisionParams {
  bool enabled = true;
  double trigger_distance_m = 0.32;  // centre to centre: ERS-7 bodies almost touching
  double cone_rad = 0.8;             // half-angle around the direction of motion
  // Holding the ball, an opponent in the way is looked for this much further out (the ball
  // sits ahead of the nose, and turning to pass takes time); 0: as without the ball. Teammates
  // are always watched as without the ball.
  double ball_reach_m = 0.0;
  // Holding the ball, the half-angle watched for opponents around the direction of motion
  // (default: cone_rad). Wider, a defender closing in from the side is met too (it pins a
  // holder on the sideline).
  double ball_cone_rad = 0.8;
  double pass_aligned_rad = 0.15;  // pass once the teammate is this well ahead
  // Pass only to a teammate at most this far behind the holder towards the enemy goal (a pass
  // back to a teammate still coming up rolls into the own half); otherwise slide past as
  // without a teammate. Large (the default): any teammate.
  double pass_max_behind_m = 10.0;
  // Pass only while no opponent is nearer than this to the line from the holder to the
  // teammate (it would take the ball, and a defender holding the ball is never robbed); a
  // holder not yet turning to pass slides past instead. 0 (the default): never blocked.
  double pass_lane_m = 0.0;
  double turn_gain = 1.5;
  // Once turning to pass, keep turning until the pass is made or the ball is lost (true), or
  // only while the collision is still imminent (false: the turn itself can take the robot in
  // the way out of the cone, and the holder turns back and forth).
  bool commit_to_pass = false;
  // Holding the ball, a wall ahead counts as a collision too: the ball (at the nose) nearer
  // than this to a side or end wall (not the goal mouth) while the robot faces into that wall
  // (within wall_cone_rad of it) and walks on. The holder then passes as above if it can,
  // and walks back at wall_back (a command, [0, 1]) while it turns, so a ball pressed into
  // a corner or beside a goal post comes free. 0 (the default): walls are not watched.
  double wall_clearance_m = 0.0;
  double wall_cone_rad = 1.0;
  double wall_back = 0.6;
  bool wall_pass = true;  // false: at a wall, only back off (passes only for robots in the way)
  // (The ball contest, contest_ball_m, is an arbiter-level setting: see ball_contest.hpp.)
  // Contesting the ball (see ball_contest.hpp), an opponent at it is walked into only while it
  // stands behind its ball as the robot sees it (bearings within this much), or while the line
  // from the robot through the ball meets the enemy goal line inside the mouth (walking on
  // carries ball and holder into the goal). Otherwise it is slid past as any robot in the way,
  // so the robot goes round its body to the ball instead of pressing it into a wall. Pi (the
  // default): always walked into.
  double contest_cone_rad = kPi;
  // Holding the ball, the holder is blocked while it walks on with an opponent in its motion's
  // cone (ball_cone_rad) nearer than contest_ball_m to the held ball: the two press the ball
  // between them. Blocked for this long without a break, the collision is taken as imminent
  // whatever the range between the centres (a defender standing sideways in the goal mouth is
  // touching the ball 0.35 m from the holder's centre): the holder turns to its nearest
  // teammate and passes, committed until it passes or loses the ball, backing off at wall_back
  // while it turns. A shorter contact is pushed through. 0 (the default): never.
  double blocked_pass_s = 0.0;
  static AvoidCollisionParams from_config(const ConfigNode& node);
};

// What avoid collision carries from one control period to the next (one per robot).
struct AvoidCollisionState {
  bool passing = false;  // turning to pass (commit_to_pass)
  // Since when the holder has been blocked (blocked_pass_s); negative: not blocked.
  double blocked_since_s = -1.0;
  bool passing_blocked = false;  // turning to pass because it was blocked
};

// The override for `proposed`, or nothing when no collision is imminent. An opponent the
// robot contests the ball with (`contest`) is not one to stop for: the robot walks on into
// the ball. `state` (optional) carries the commitment to a pass between periods.
std::optional<Decision> avoid_collision(const world_model::WorldModel& world,
                                        const Decision& proposed,
                                        const AvoidCollisionParams& params,
                                        const BallContest& contest = {},
                                        AvoidCollisionState* state = nullptr);

}  // namespace tacit::arbiter
