#pragma once
// Shared by the in-process probes (diagnostics, not tests): the team of agent cores a
// scenario names, what an agent makes of the sim's ready-made sensing (without DDS: the
// agent itself converts from the DDS message), and defend object's judge as tacit-eval
// applies it. The sim side, the lockstep tick, is tacit::sim::Stepper's.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tacit/agent/agent_core.hpp"
#include "tacit/eval/judges.hpp"
#include "tacit/sim/scenario.hpp"
#include "tacit/sim/world.hpp"

namespace tacit::probe {

using Cores = std::vector<std::unique_ptr<agent::AgentCore>>;

// One core per robot of the scenario, in its order; `config` gives each robot's
// configuration (by default the one its scenario entry names).
inline Cores make_cores(
    const sim::Scenario& scenario, const FieldModel& field,
    const std::function<agent::AgentConfig(const sim::RobotSpec&)>& config =
        [](const sim::RobotSpec& r) { return agent::AgentConfig::load(r.config); }) {
  Cores cores;
  for (const auto& r : scenario.robots) {
    cores.push_back(std::make_unique<agent::AgentCore>(r.id, r.team, field, config(r)));
  }
  return cores;
}

inline void start_episode(Cores& cores, std::uint64_t seed) {
  for (auto& c : cores) c->start_episode(seed);
}

inline sim::Command to_command(const arbiter::Decision& d) {
  return {d.forward, d.strafe, d.turn, static_cast<sim::Action>(d.action)};
}

inline agent::Perception to_perception(const sim::SensingFrame& f, double stamp_s) {
  agent::Perception p;
  p.stamp_s = stamp_s;
  p.odometry = f.odometry;
  p.holding_ball = f.holding_ball;
  for (std::size_t k = 0; k < f.landmark_count; ++k) {
    p.landmarks.push_back(
        {f.landmarks[k].landmark_id, f.landmarks[k].range_m, f.landmarks[k].bearing_rad});
  }
  for (std::size_t k = 0; k < f.object_count; ++k) {
    p.objects.push_back({f.objects[k].kind == sim::ObjectKind::kBall, f.objects[k].team,
                         f.objects[k].bearing_rad, f.objects[k].range_m});
  }
  return p;
}

struct DefendVerdict {
  bool scored_against = false;  // the defender's team conceded the episode's goal
  bool defended = false;        // no goal against, and the defender ends in the way
};

// Defend object's judge on the world as an episode ended with `outcome`, as tacit-eval
// applies it to the last truth frame.
inline DefendVerdict judge_defence(const sim::World& world, sim::EpisodeOutcome outcome,
                                   const std::string& defender, const FieldModel& field) {
  const sim::Scenario& scenario = world.scenario();
  eval::TruthFrame frame;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    frame.robots.push_back({scenario.robots[i].id, scenario.robots[i].team, world.robot_pose(i),
                            world.ball_holder() == static_cast<int>(i)});
  }
  const Team team = scenario.robots[static_cast<std::size_t>(scenario.robot_index(defender))].team;
  DefendVerdict v;
  v.scored_against =
      (outcome == sim::EpisodeOutcome::kGoalFor && team != scenario.attacking_team) ||
      (outcome == sim::EpisodeOutcome::kGoalAgainst && team == scenario.attacking_team);
  sim::DefendEvaluation spec{defender};
  for (const auto& e : scenario.evaluate.defend) {
    if (e.robot == defender) spec = e;
  }
  v.defended = !v.scored_against && eval::between_attacker_and_goal(frame, spec, field);
  return v;
}

}  // namespace tacit::probe
