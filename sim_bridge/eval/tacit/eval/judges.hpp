#pragma once
// Judges of single behaviours, computed from ground truth frames (DDS-free): how much of an
// episode a robot kept its trained distance to a teammate (move in parallel), and whether a
// defender ended between the attacker and its own goal (defend object).

#include <string>
#include <vector>

#include "tacit/field.hpp"
#include "tacit/geometry.hpp"
#include "tacit/sim/scenario.hpp"

namespace tacit::eval {

struct RobotState {
  std::string id;
  Team team = Team::kBlue;
  Pose2 pose;
  bool holding_ball = false;
};

struct TruthFrame {
  double stamp_s = 0;  // sim clock
  std::vector<RobotState> robots;
  const RobotState* find(const std::string& id) const;
};

// Time-weighted share of an episode in which |distance(robot, reference) - distance_m| is
// within the tolerance (inclusive); each frame counts for the sim time since the previous
// one, so a dropped frame does not bias the share. Also whether the last frame was in band.
class ParallelJudge {
 public:
  explicit ParallelJudge(sim::ParallelEvaluation spec) : spec_(std::move(spec)) {}
  void reset();
  void on_frame(const TruthFrame& frame);
  bool in_band(const TruthFrame& frame) const;
  double in_band_s() const { return in_band_s_; }
  double total_s() const { return total_s_; }
  double fraction() const { return total_s_ > 0 ? in_band_s_ / total_s_ : 0.0; }
  bool at_end() const { return last_in_band_; }
  const sim::ParallelEvaluation& spec() const { return spec_; }

 private:
  sim::ParallelEvaluation spec_;
  double in_band_s_ = 0, total_s_ = 0;
  double last_stamp_s_ = 0;
  bool have_last_ = false, last_in_band_ = false;
};

// The attacker a defender faces: the opponent holding the ball, else the opponent nearest the
// defender's own goal. Null when the defender or every opponent is missing.
const RobotState* attacker_of(const TruthFrame& frame, const RobotState& defender,
                              const FieldModel& field);

// True when the defender stands between the attacker and its own goal: its centre projects
// strictly inside the goal-attacker segment and lies within `tolerance_m` of it.
bool between_attacker_and_goal(const TruthFrame& frame, const sim::DefendEvaluation& spec,
                               const FieldModel& field);

}  // namespace tacit::eval
