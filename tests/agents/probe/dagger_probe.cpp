// dagger_probe: a DDS-free, in-process prototype of corrective demonstration for defend
// object (DAgger; Chernova & Veloso's confidence-based autonomy): round 0 the scripted trainer
// drives the trainee on its belief, as `deploy/tacit train` does; each later round the trainee
// drives with the case-base learnt so far while the trainer watches, its command on every
// visited state is the recorded output, and it takes over when the learnt command differs
// from it by more than --takeover (Chebyshev over the axes). After every round the
// case-base is rebuilt from all logs, and the eval scenario measures it. A diagnostic, not a
// test: figures that count are the real eval's.
//
//   dagger_probe --train scenarios/train_defend_object.yaml
//                --eval scenarios/eval_defend_object.yaml --out /tmp/dagger_probe

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "probe_support.hpp"
#include "tacit/agent/agent_core.hpp"
#include "tacit/casebase/log_samples.hpp"
#include "tacit/cbr/review.hpp"
#include "tacit/config.hpp"
#include "tacit/sim/scenario.hpp"
#include "tacit/sim/stepper.hpp"
#include "tacit/teleop/demonstrator.hpp"
#include "tacit/training/training_log.hpp"

using namespace tacit;

namespace {

// What the trainer sees when it acts on robot `core`'s belief: its pose estimate and the
// nearest opponent it believes in.
teleop::TruthSnapshot belief_snapshot(const agent::AgentCore& core, Team team, double stamp_s) {
  const auto& wm = core.world();
  teleop::TruthSnapshot snap;
  snap.stamp_s = stamp_s;
  snap.team = team;
  snap.trainee = wm.self_pose();
  if (const auto opp = wm.nearest_opponent()) snap.opponents.push_back(Pose2{opp->x, opp->y, 0});
  return snap;
}

const char* kSlip =
    "localization: {odom_slip_fraction: 0.8, odom_slip_min_scale: -1.0, odom_slip_contact_m: "
    "0.4}\n";

agent::AgentConfig learnt_config(const std::string& casebase) {
  const std::string text =
      "controller: learnt_behavior\nbehavior:\n  name: defend_object\n  casebase: " + casebase +
      "\n  bind: {object1: own_goal, object2: nearest_opponent}\n" + kSlip;
  return agent::AgentConfig::from_config(ConfigNode::from_string(text, "learnt"));
}

// The scenario's team, the trainee r1 driving with `casebase` (its own config when empty).
probe::Cores team_with_trainee(const sim::Scenario& scenario, const FieldModel& field,
                               const std::string& casebase) {
  return probe::make_cores(scenario, field, [&](const sim::RobotSpec& r) {
    return r.id == "r1" && !casebase.empty() ? learnt_config(casebase)
                                             : agent::AgentConfig::load(r.config);
  });
}

struct Options {
  double demo_s = 300, round_s = 300, takeover = 0.3, beta = 0;
  // Each command paired with the perception it answers, as deploy/tacit train builds defend
  // object (tacit-casebase build --command-lag-s 0.3); 0: the record's own perception.
  double command_lag_s = 0.3;
  int rounds = 3, episodes = 50;
  bool lag = false;  // the trainer sees the belief of the tick before, as tacit-teleop does
  long long seed = 1, train_seed = 1;
  std::string sees0 = "belief", sees = "belief";  // the trainer's view: round 0, later rounds
  std::string order = "append", review = "keep-first", out = "/tmp/dagger_probe";
};

// One training run of `seconds` sim seconds on the train scenario. With a case-base, the
// trainee drives with it and the trainer corrects; without one, the trainer drives.
void train_round(const sim::Scenario& scenario, const std::string& casebase, const Options& o,
                 int round, const std::string& log_path) {
  const FieldModel field = FieldModel::standard();
  sim::Stepper stepper(field, scenario, /*camera=*/false);
  const sim::World& world = stepper.world();
  probe::Cores cores = team_with_trainee(scenario, field, casebase);
  const std::size_t di = static_cast<std::size_t>(scenario.robot_index("r1"));
  teleop::DemonstratorParams params;
  params.seed = static_cast<std::uint64_t>(o.train_seed) * 100 + static_cast<std::uint64_t>(round);
  teleop::Demonstrator demo(cbr::Behavior::kDefendObject, field, params);
  std::mt19937_64 rng(params.seed * 7919 + 17);
  std::bernoulli_distribution expert(o.beta);
  training::TrainingLogHeader header;
  header.robot = "r1";
  header.behavior = "defend_object";
  header.bindings = {{"object1", "own_goal"}, {"object2", "nearest_opponent"}};
  header.source = "dagger_probe round " + std::to_string(round);
  training::TrainingLogWriter log(log_path, header);
  double trained = 0;
  long took_over = 0, steps = 0;
  std::uint32_t episode = 0;
  std::uint64_t seq = 0;
  while (trained < o.round_s) {
    const std::uint64_t es = rng();
    stepper.reset_episode(es);
    probe::start_episode(cores, es);
    demo.start_run(0);
    ++episode;
    teleop::TruthSnapshot prev;
    prev.trainee = world.robot_pose(di);
    sim::EpisodeOutcome outcome = sim::EpisodeOutcome::kRunning;
    while (outcome == sim::EpisodeOutcome::kRunning && !demo.run_finished() &&
           trained < o.round_s) {
      const double stamp = stepper.stamp_s();
      const std::uint64_t tick = stepper.tick();
      outcome = stepper.step([&](std::size_t i, const sim::SensingFrame& f) {
        const arbiter::Decision dec = cores[i]->step(probe::to_perception(f, stamp));
        sim::Command cmd = probe::to_command(dec);
        if (i == di) {
          teleop::TruthSnapshot snap = belief_snapshot(*cores[i], scenario.robots[i].team, stamp);
          if (o.lag) {
            const teleop::TruthSnapshot now = snap;
            snap.trainee = prev.trainee;
            snap.opponents = tick > 0 ? prev.opponents : std::vector<Pose2>{};
            prev = now;
          }
          if ((casebase.empty() ? o.sees0 : o.sees) == "truth") {
            snap.trainee = world.robot_pose(i);
            snap.opponents.clear();
            for (std::size_t j = 0; j < cores.size(); ++j) {
              if (scenario.robots[j].team != scenario.robots[i].team) {
                snap.opponents.push_back(world.robot_pose(j));
              }
            }
          }
          const teleop::DemoCommand c = demo.command(snap);
          const double diff =
              std::max({std::abs(c.forward - dec.forward), std::abs(c.strafe - dec.strafe),
                        std::abs(c.turn - dec.turn)});
          const bool take = casebase.empty() || diff > o.takeover || expert(rng);
          if (take) cmd = {c.forward, c.strafe, c.turn, sim::Action::kNone};
          took_over += take;
          ++steps;
          if (tick > 0) {  // the trainer cannot know an episode's first tick
            const auto& wm = cores[i]->world();
            const auto opp = wm.nearest_opponent();
            training::TrainingRecord r;
            r.seq = ++seq;
            r.stamp_s = stamp;
            r.episode = episode;
            r.robot = wm.self_pose();
            r.position_sigma_m = wm.self_sigma_m();
            r.nearest_opponent = {opp.has_value(), opp ? opp->x : 0, opp ? opp->y : 0};
            const Vec2 g = field.own_goal(wm.team());
            r.own_goal = {true, g.x, g.y};
            const Vec2 e = field.enemy_goal(wm.team());
            r.enemy_goal = {true, e.x, e.y};
            r.forward = c.forward;
            r.strafe = c.strafe;
            r.turn = c.turn;
            log.append(r);
          }
        }
        return cmd;
      });
      trained += scenario.control_period_s;
    }
  }
  log.sync();
  std::printf("round %d: %lu records, %d runs, trainer's command executed %.2f of the time\n",
              round, static_cast<unsigned long>(log.written()), episode,
              steps ? static_cast<double>(took_over) / static_cast<double>(steps) : 0.0);
}

std::string build(const std::vector<std::string>& logs, const Options& o, int round) {
  std::vector<std::string> ordered = logs;
  if (o.order == "prepend")
    std::reverse(ordered.begin() + 1, ordered.end()),
        std::rotate(ordered.begin(), ordered.begin() + 1, ordered.end());
  casebase::BuildReport rep =
      casebase::build_from_logs(ordered, cbr::Behavior::kDefendObject, cbr::BuildOptions{},
                                casebase::LogFilter{.command_lag_s = o.command_lag_s});
  const auto s = cbr::apply_review_policy(rep.case_base, *cbr::parse_review_policy(o.review));
  const std::string path = o.out + "/cb_" + std::to_string(round) + ".csv";
  cbr::write_case_base(path, rep.case_base);
  std::printf("round %d: raw=%zu filtered=%zu clustered=%zu conflicts=%zu kept=%zu dropped=%zu\n",
              round, static_cast<std::size_t>(rep.case_base.counts.raw),
              static_cast<std::size_t>(rep.case_base.counts.filtered),
              static_cast<std::size_t>(rep.case_base.counts.clustered),
              static_cast<std::size_t>(rep.case_base.counts.conflicts),
              static_cast<std::size_t>(s.kept), static_cast<std::size_t>(s.dropped));
  return path;
}

int evaluate(const sim::Scenario& scenario, const std::string& casebase, const Options& o) {
  const FieldModel field = FieldModel::standard();
  sim::Stepper stepper(field, scenario, /*camera=*/false);
  probe::Cores cores = team_with_trainee(scenario, field, casebase);
  const std::size_t di = static_cast<std::size_t>(scenario.robot_index("r1"));
  int defended = 0;
  teleop::DemonstratorParams exact;
  exact.reaction_delay_s = 0;
  exact.axis_noise = 0;
  teleop::Demonstrator reference(cbr::Behavior::kDefendObject, field, exact);
  double err = 0;
  long n = 0, far = 0;
  for (int k = 0; k < o.episodes; ++k) {
    const std::uint64_t es =
        sim::episode_seed(static_cast<std::uint64_t>(o.seed), static_cast<std::uint32_t>(k));
    stepper.reset_episode(es);
    probe::start_episode(cores, es);
    sim::EpisodeOutcome outcome = sim::EpisodeOutcome::kRunning;
    while (outcome == sim::EpisodeOutcome::kRunning) {
      const double stamp = stepper.stamp_s();
      outcome = stepper.step([&](std::size_t i, const sim::SensingFrame& f) {
        const arbiter::Decision dec = cores[i]->step(probe::to_perception(f, stamp));
        if (i == di) {
          teleop::TruthSnapshot snap = belief_snapshot(*cores[i], scenario.robots[i].team, stamp);
          if (!snap.opponents.empty()) {
            const teleop::DemoCommand c = reference.command(snap);
            const double e =
                std::max({std::abs(c.forward - dec.forward), std::abs(c.strafe - dec.strafe),
                          std::abs(c.turn - dec.turn)});
            err += e, ++n, far += e > 0.5;
          }
        }
        return probe::to_command(dec);
      });
    }
    defended += probe::judge_defence(stepper.world(), outcome, "r1", field).defended;
  }
  std::printf("  imitation error vs the exact trainer: mean %.3f, > 0.5 in %.3f of %ld ticks\n",
              n ? err / static_cast<double>(n) : 0.0,
              n ? static_cast<double>(far) / static_cast<double>(n) : 0.0, n);
  return defended;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dagger_probe"};
  std::string train_path, eval_path;
  Options o;
  app.add_option("--train", train_path)->required();
  app.add_option("--eval", eval_path)->required();
  app.add_option("--demo-s", o.demo_s);
  app.add_option("--round-s", o.round_s);
  app.add_option("--rounds", o.rounds);
  app.add_option("--takeover", o.takeover);
  app.add_option("--beta", o.beta);
  app.add_option("--command-lag-s", o.command_lag_s, "as tacit-casebase build's")
      ->check(CLI::Range(0.0, 5.0));
  app.add_option("--episodes", o.episodes);
  app.add_option("--seed", o.seed, "the eval's seed");
  app.add_option("--train-seed", o.train_seed, "the trainer's seed");
  app.add_option("--order", o.order)->check(CLI::IsMember({"append", "prepend"}));
  app.add_option("--review", o.review);
  app.add_flag("--lag", o.lag, "the trainer acts on the belief of the tick before");
  app.add_option("--sees0", o.sees0)->check(CLI::IsMember({"belief", "truth"}));
  app.add_option("--sees", o.sees)->check(CLI::IsMember({"belief", "truth"}));
  app.add_option("--out", o.out);
  CLI11_PARSE(app, argc, argv);
  std::filesystem::create_directories(o.out);
  const sim::Scenario train = sim::Scenario::load(train_path);
  const sim::Scenario ev = sim::Scenario::load(eval_path);
  std::vector<std::string> logs;
  std::string cb;
  for (int round = 0; round <= o.rounds; ++round) {
    const std::string log = o.out + "/log_" + std::to_string(round) + ".csv";
    std::filesystem::remove(log);
    Options ro = o;
    if (round == 0) ro.round_s = o.demo_s;
    train_round(train, cb, ro, round, log);
    logs.push_back(log);
    cb = build(logs, o, round);
    std::printf("round %d: defended %d/%d\n", round, evaluate(ev, cb, o), o.episodes);
    std::fflush(stdout);
  }
  return 0;
}
