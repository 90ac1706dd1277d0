// defend_probe: a DDS-free, in-process stand-in for `deploy/tacit eval` on a defend scenario
// (sim World + one AgentCore per robot, same tick order as the lockstep sim bridge), that
// also measures how far the defender's belief is from the truth. A diagnostic, not a test:
// figures that count are the real eval's.
//
//   defend_probe --scenario deploy/scenarios/eval_defend_object.yaml --episodes 50 --seed 1
//                [--defender r1] [--drive agent|trainer_truth|trainer_belief]

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "probe_support.hpp"
#include "tacit/agent/agent_core.hpp"
#include "tacit/sim/scenario.hpp"
#include "tacit/sim/stepper.hpp"
#include "tacit/teleop/demonstrator.hpp"

using namespace tacit;

int main(int argc, char** argv) {
  CLI::App app{"defend_probe"};
  std::string scenario_path, defender_id = "r1", drive = "agent";
  int episodes = 50;
  long long seed = 1;
  bool verbose = false, true_odometry = false;
  app.add_option("--scenario", scenario_path)->required();
  app.add_option("--episodes", episodes);
  app.add_option("--seed", seed);
  app.add_option("--defender", defender_id);
  app.add_option("--drive", drive)
      ->check(CLI::IsMember({"agent", "trainer_truth", "trainer_belief", "trainer_belief_pose",
                             "trainer_belief_opponent"}));
  app.add_flag("-v", verbose);
  app.add_flag("--true-odometry", true_odometry, "the defender's odometry is the true motion");
  CLI11_PARSE(app, argc, argv);

  const sim::Scenario scenario = sim::Scenario::load(scenario_path);
  const FieldModel field = FieldModel::standard();  // detections: ids as the sim's
  sim::Stepper stepper(field, scenario, /*camera=*/false);
  const sim::World& world = stepper.world();
  probe::Cores cores = probe::make_cores(scenario, field);
  const int d = scenario.robot_index(defender_id);
  if (d < 0) return 2;
  const auto di = static_cast<std::size_t>(d);
  teleop::Demonstrator demo(cbr::Behavior::kDefendObject, field, {});
  teleop::DemonstratorParams exact;
  exact.reaction_delay_s = 0;
  exact.axis_noise = 0;
  teleop::Demonstrator reference(cbr::Behavior::kDefendObject, field, exact);

  int defended = 0;
  double pose_err = 0, goal_err = 0, att_err = 0;
  long ticks = 0, ghost_ticks = 0, no_opp_ticks = 0, wrong_opp_ticks = 0;
  for (int k = 0; k < episodes; ++k) {
    const std::uint64_t es =
        sim::episode_seed(static_cast<std::uint64_t>(seed), static_cast<std::uint32_t>(k));
    stepper.reset_episode(es);
    probe::start_episode(cores, es);
    demo.start_run(0);
    sim::EpisodeOutcome outcome = sim::EpisodeOutcome::kRunning;
    std::vector<Pose2> last_truth;
    for (std::size_t i = 0; i < cores.size(); ++i) last_truth.push_back(world.robot_pose(i));
    double ep_pose = 0, ep_goal = 0, ep_att = 0;
    long ep_ticks = 0;
    while (outcome == sim::EpisodeOutcome::kRunning) {
      const double stamp = stepper.stamp_s();
      outcome = stepper.step([&](std::size_t i, const sim::SensingFrame& f) {
        if (verbose && i == di && stamp < 5) {
          std::printf("    sense t=%.1f pan=%.2f lm=%zu obj=%zu:", stamp, f.head_pan_rad,
                      f.landmark_count, f.object_count);
          for (std::size_t j = 0; j < f.object_count; ++j) {
            std::printf(" (%d r%.2f b%.2f)", static_cast<int>(f.objects[j].kind),
                        f.objects[j].range_m, f.objects[j].bearing_rad);
          }
          std::printf("\n");
        }
        agent::Perception perception = probe::to_perception(f, stamp);
        if (true_odometry && i == di) {
          perception.odometry = world.robot_pose(i).relative_to(last_truth[i]);
        }
        last_truth[i] = world.robot_pose(i);
        const arbiter::Decision dec = cores[i]->step(perception);
        sim::Command cmd = probe::to_command(dec);
        if (i == di) {
          const auto& wm = cores[i]->world();
          const Pose2 truth = world.robot_pose(i);
          const Pose2 belief = wm.self_pose();
          // The attacker, by truth: the nearest opponent to our goal.
          const Vec2 goal = field.own_goal(scenario.robots[i].team);
          int att = -1;
          double best = 1e9;
          for (std::size_t j = 0; j < cores.size(); ++j) {
            if (scenario.robots[j].team == scenario.robots[i].team) continue;
            const double dist = (world.robot_pose(j).position() - goal).norm();
            if (dist < best) best = dist, att = static_cast<int>(j);
          }
          const Vec2 att_truth = world.robot_pose(static_cast<std::size_t>(att)).position();
          const double pe = (truth.position() - belief.position()).norm();
          const double ge = (truth.to_local(goal) - belief.to_local(goal)).norm();
          const auto opp = wm.nearest_opponent();
          if (wm.opponents().size() > 1) {
            ++ghost_ticks;
            if (verbose) {
              std::printf("  ghost t=%.1f pan=%.2f:", stamp, f.head_pan_rad);
              for (const auto& o : wm.opponents()) {
                const Polar p = polar_from(belief, o.position);
                std::printf(" (%.2f,%.2f age %.1f r %.2f b %.2f )", o.position.x, o.position.y,
                            stamp - o.stamp_s, p.range, p.bearing);
              }
              std::printf("\n");
            }
          }
          double ae = 0;
          if (opp) {
            ae = (truth.to_local(att_truth) - belief.to_local(*opp)).norm();
            if (ae > 0.3) ++wrong_opp_ticks;
          } else {
            ++no_opp_ticks;
          }
          ep_pose += pe, ep_goal += ge, ep_att += ae, ++ep_ticks;
          teleop::TruthSnapshot bsnap;
          bsnap.stamp_s = stamp;
          bsnap.team = scenario.robots[i].team;
          bsnap.trainee = belief;
          if (opp) bsnap.opponents.push_back(Pose2{opp->x, opp->y, 0});
          const teleop::DemoCommand ref = reference.command(bsnap);
          if (verbose && stepper.tick() % 5 == 0) {
            std::printf("    ref(%.2f,%.2f,%.2f) case %d d=%.1f\n", ref.forward, ref.strafe,
                        ref.turn, dec.activation_count ? dec.activations[0].case_id : -2,
                        dec.activation_count ? dec.activations[0].case_distance : -1.0);
            std::printf(
                "  t=%.1f true(%.2f,%.2f,%.0f) est(%.2f,%.2f,%.0f) att(%.2f,%.2f) opp%s(%.2f,%.2f) "
                "n=%zu cmd(%.2f,%.2f,%.2f)\n",
                stamp, truth.x, truth.y, truth.theta * 57.3, belief.x, belief.y,
                belief.theta * 57.3, att_truth.x, att_truth.y, opp ? "" : "-", opp ? opp->x : 0.0,
                opp ? opp->y : 0.0, wm.opponents().size(), cmd.forward, cmd.strafe, cmd.turn);
          }
          if (drive != "agent") {
            teleop::TruthSnapshot snap;
            snap.stamp_s = stamp;
            snap.team = scenario.robots[i].team;
            snap.trainee = truth;
            snap.opponents = {Pose2{att_truth.x, att_truth.y, 0}};
            const bool bpose = drive == "trainer_belief" || drive == "trainer_belief_pose";
            const bool bopp = drive == "trainer_belief" || drive == "trainer_belief_opponent";
            if (bpose) snap.trainee = belief;
            if (bopp) {
              snap.opponents.clear();
              if (opp) snap.opponents.push_back(Pose2{opp->x, opp->y, 0});
            }
            const teleop::DemoCommand dc = demo.command(snap);
            cmd = {dc.forward, dc.strafe, dc.turn, sim::Action::kNone};
          }
        }
        return cmd;
      });
    }
    const probe::DefendVerdict verdict = probe::judge_defence(world, outcome, defender_id, field);
    defended += verdict.defended;
    std::printf("episode %d seed %llu: %s%s t=%.1f pose_err=%.2f goal_err=%.2f att_err=%.2f\n", k,
                static_cast<unsigned long long>(es), verdict.defended ? "defended" : "NOT",
                verdict.scored_against ? " (goal)" : "", world.episode_time_s(), ep_pose / ep_ticks,
                ep_goal / ep_ticks, ep_att / ep_ticks);
    pose_err += ep_pose, goal_err += ep_goal, att_err += ep_att, ticks += ep_ticks;
  }
  std::printf(
      "defended=%d/%d pose_err=%.3f goal_rel_err=%.3f attacker_rel_err=%.3f ghost_ticks=%ld "
      "wrong_opp_ticks=%ld no_opp_ticks=%ld ticks=%ld\n",
      defended, episodes, pose_err / ticks, goal_err / ticks, att_err / ticks, ghost_ticks,
      wrong_opp_ticks, no_opp_ticks, ticks);
  return 0;
}
