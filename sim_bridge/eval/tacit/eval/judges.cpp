#include "tacit/eval/judges.hpp"

#include <cmath>
#include <limits>

namespace tacit::eval {

const RobotState* TruthFrame::find(const std::string& id) const {
  for (const RobotState& r : robots) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

void ParallelJudge::reset() {
  in_band_s_ = total_s_ = last_stamp_s_ = 0;
  have_last_ = last_in_band_ = false;
}

bool ParallelJudge::in_band(const TruthFrame& frame) const {
  const RobotState* me = frame.find(spec_.robot);
  const RobotState* ref = frame.find(spec_.reference);
  if (!me || !ref) return false;
  const double d = (me->pose.position() - ref->pose.position()).norm();
  return std::abs(d - spec_.distance_m) <= spec_.tolerance_m;
}

void ParallelJudge::on_frame(const TruthFrame& frame) {
  const bool in = in_band(frame);
  if (have_last_ && frame.stamp_s > last_stamp_s_) {
    const double dt = frame.stamp_s - last_stamp_s_;
    total_s_ += dt;
    if (in) in_band_s_ += dt;
  }
  have_last_ = true;
  last_stamp_s_ = frame.stamp_s;
  last_in_band_ = in;
}

const RobotState* attacker_of(const TruthFrame& frame, const RobotState& defender,
                              const FieldModel& field) {
  const Vec2 goal = field.own_goal(defender.team);
  const RobotState* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const RobotState& r : frame.robots) {
    if (r.team == defender.team) continue;
    if (r.holding_ball) return &r;
    const double d = (r.pose.position() - goal).norm();
    if (d < best_d) best_d = d, best = &r;
  }
  return best;
}

bool between_attacker_and_goal(const TruthFrame& frame, const sim::DefendEvaluation& spec,
                               const FieldModel& field) {
  const RobotState* me = frame.find(spec.robot);
  if (!me) return false;
  const RobotState* attacker = attacker_of(frame, *me, field);
  if (!attacker) return false;
  const Vec2 g = field.own_goal(me->team);
  const Vec2 ga = attacker->pose.position() - g;
  const Vec2 gd = me->pose.position() - g;
  const double len2 = ga.x * ga.x + ga.y * ga.y;
  if (len2 <= 0) return false;
  const double t = (gd.x * ga.x + gd.y * ga.y) / len2;
  if (t <= 0 || t >= 1) return false;
  const Vec2 foot = g + t * ga;
  return (me->pose.position() - foot).norm() <= spec.tolerance_m;
}

}  // namespace tacit::eval
