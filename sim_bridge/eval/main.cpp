// tacit-eval: runs a configuration over many seeded episodes, as a DDS participant beside
// the sim bridge and the agents (no process restarts: each episode starts with a reset on
// sim/control), and reports success rate, its 95 % interval, time to goal, passes and
// collisions.

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "tacit/contract/cli.hpp"
#include "tacit/contract/dds.hpp"
#include "tacit/contract/shell.hpp"
#include "tacit/eval/judges.hpp"
#include "tacit/eval/report.hpp"
#include "tacit/sim/scenario.hpp"

namespace {

using namespace tacit;
using namespace tacit::contract::shell;

// Completed passes: the ball leaves one attacker and the next holder is a teammate.
class PassCounter {
 public:
  explicit PassCounter(Team attackers) : attackers_(attackers) {}
  void reset() { last_holder_.clear(), passes_ = 0; }
  void on_truth(const msg::SimTruth& t) {
    for (const auto& r : t.robots()) {
      if (!r.holding_ball()) continue;
      const std::string id = r.robot_id().to_string();
      if (!last_holder_.empty() && id != last_holder_ && last_team_ == attackers_ &&
          static_cast<Team>(r.team()) == attackers_) {
        ++passes_;
      }
      last_holder_ = id;
      last_team_ = static_cast<Team>(r.team());
    }
  }
  int passes() const { return passes_; }

 private:
  Team attackers_;
  std::string last_holder_;
  Team last_team_ = Team::kBlue;
  int passes_ = 0;
};

eval::TruthFrame to_frame(const msg::SimTruth& t) {
  eval::TruthFrame f;
  f.stamp_s = t.stamp();
  f.robots.reserve(t.robots().size());
  for (const auto& r : t.robots()) {
    f.robots.push_back({r.robot_id().to_string(), static_cast<Team>(r.team()),
                        Pose2{r.pose().x(), r.pose().y(), r.pose().theta()}, r.holding_ball()});
  }
  return f;
}

class Progress {
 public:
  explicit Progress(int total) : total_(total), tty_(isatty(STDERR_FILENO)), start_(Clock::now()) {}
  void update(int done, int successes) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double eta = done > 0 ? elapsed / done * (total_ - done) : 0;
    if (tty_) {
      const int width = 30, filled = total_ ? width * done / total_ : width;
      std::fprintf(stderr, "\r[%s%s] %d/%d  goals %d  ETA %.0fs ", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), done, total_, successes, eta);
      if (done == total_) std::fprintf(stderr, "\n");
    } else if (done == total_ || done * 10 / total_ != last_decile_) {
      last_decile_ = done * 10 / total_;
      std::fprintf(stderr, "progress %d/%d episodes, %d goals, ETA %.0f s\n", done, total_,
                   successes, eta);
    }
  }

 private:
  int total_;
  bool tty_;
  Clock::time_point start_;
  int last_decile_ = -1;
};

int run(const std::string& scenario_path, int episodes, std::uint64_t seed,
        const std::vector<std::uint64_t>& given_seeds, const std::string& out,
        double episode_wall_timeout_s, const std::string& trace_path) {
  if (!given_seeds.empty()) episodes = static_cast<int>(given_seeds.size());
  const sim::Scenario scenario = sim::Scenario::load(scenario_path);
  // --trace: every truth frame of every episode, one object a line, so a person can see
  // where each robot and the ball were (flushed at each episode's end).
  std::FILE* trace = nullptr;
  if (!trace_path.empty()) {
    trace = std::fopen(trace_path.c_str(), "w");
    if (!trace) {
      throw std::runtime_error(
          fmt::format("{}: cannot write: {}", trace_path, std::strerror(errno)));
    }
    std::fputs("# tacit-eval trace: truth of every tick; m, degrees, sim seconds\n", trace);
    std::fputs("episode,stamp_s,object,x_m,y_m,theta_deg,holding_ball\n", trace);
  }
  contract::Participant participant({.name = "tacit_eval"});
  auto control = participant.writer(topics::kSimControl);
  auto game = participant.reader(topics::kGameState);
  auto truth = participant.reader(topics::kSimTruth);
  // --trace also records each robot's own account of its decision (AgentStatus): its
  // command and the behaviours behind it, with weights and case ids.
  std::FILE* status_trace = nullptr;
  decltype(participant.reader(topics::kAgentStatus)) statuses;
  // And each robot's shared estimate in trace.csv (object est_<id>; holding_ball its
  // has_ball) with the ball it believes in (object ball_<id>), beside the truth.
  decltype(participant.reader(topics::kTeamPose)) poses;
  if (trace) {
    const std::string status_path = trace_path + ".status.csv";
    status_trace = std::fopen(status_path.c_str(), "w");
    if (!status_trace) {
      throw std::runtime_error(
          fmt::format("{}: cannot write: {}", status_path, std::strerror(errno)));
    }
    std::fputs("# tacit-eval status trace: each robot's command and behaviours each tick\n",
               status_trace);
    std::fputs("episode,stamp_s,robot,forward,strafe,turn,action,behaviors\n", status_trace);
    statuses = participant.reader(topics::kAgentStatus);
    poses = participant.reader(topics::kTeamPose);
  }
  contract::DataWaiter waiter;
  waiter.attach(*game);
  waiter.attach(*truth);

  // The sim says it is ready (warm-up done) with a 'waiting' game state.
  const auto ready_deadline = Clock::now() + std::chrono::seconds(60);
  bool ready = false;
  while (!ready && Clock::now() < ready_deadline && !contract::shutdown_requested()) {
    waiter.wait(std::chrono::milliseconds(100));
    game->take([&](const msg::GameState& g) { ready |= g.phase() == msg::PHASE_WAITING; });
    truth->take([](const msg::SimTruth&) {});
  }
  if (!ready && contract::shutdown_requested()) {
    // Stopped before any episode: deploy/tacit does so when the launch failed, and says why.
    spdlog::debug("stopped by a signal before the sim bridge was ready");
    return 1;
  }
  if (!ready) {
    fmt::print(stderr,
               "tacit-eval: the sim bridge never became ready (is it running with "
               "--controlled on this domain?)\n");
    return 1;
  }

  std::vector<eval::EpisodeRow> rows;
  PassCounter passes(scenario.attacking_team);
  const FieldModel field = FieldModel::standard();
  std::vector<eval::ParallelJudge> parallel;
  std::vector<std::string> parallel_names, defend_names;
  for (const auto& p : scenario.evaluate.parallel) {
    parallel.emplace_back(p);
    parallel_names.push_back(p.robot + "~" + p.reference);
  }
  for (const auto& d : scenario.evaluate.defend) defend_names.push_back(d.robot);
  eval::TruthFrame last_frame;
  Progress progress(episodes);
  const auto started = Clock::now();
  double sim_seconds = 0;
  std::uint32_t request = 0;
  int successes = 0;
  for (int k = 0; k < episodes && !contract::shutdown_requested(); ++k) {
    eval::EpisodeRow row;
    row.episode = static_cast<std::uint32_t>(k);
    row.seed = given_seeds.empty() ? sim::episode_seed(seed, row.episode)
                                   : given_seeds[static_cast<std::size_t>(k)];
    msg::SimControl reset;
    reset.request_id(++request);
    reset.command(msg::SIM_RESET);
    reset.seed(row.seed);
    control.write(reset);
    passes.reset();
    for (auto& j : parallel) j.reset();
    last_frame = {};
    bool running = false, ended = false;
    auto asked = Clock::now();
    const auto episode_started = Clock::now();
    while (!ended && !contract::shutdown_requested()) {
      waiter.wait(std::chrono::milliseconds(50));
      truth->take([&](const msg::SimTruth& t) {
        if (!running || t.episode() != row.episode) return;
        passes.on_truth(t);
        if (trace) {
          fmt::print(trace, "{},{:.2f},ball,{:.4f},{:.4f},,\n", k, t.stamp(), t.ball().x(),
                     t.ball().y());
          for (const auto& r : t.robots()) {
            fmt::print(trace, "{},{:.2f},{},{:.4f},{:.4f},{:.1f},{:d}\n", k, t.stamp(),
                       r.robot_id().to_string(), r.pose().x(), r.pose().y(),
                       r.pose().theta() * 180 / 3.14159265358979, r.holding_ball() ? 1 : 0);
          }
        }
        if (scenario.evaluate.empty()) return;
        last_frame = to_frame(t);
        for (auto& j : parallel) j.on_frame(last_frame);
      });
      if (poses) {
        poses->take([&](const msg::PoseEstimate& p) {
          if (!running) return;
          fmt::print(trace, "{},{:.2f},est_{},{:.4f},{:.4f},{:.1f},{:d}\n", k, p.stamp(),
                     p.robot_id(), p.pose().x(), p.pose().y(),
                     p.pose().theta() * 180 / 3.14159265358979, p.has_ball() ? 1 : 0);
          if (p.ball_seen()) {
            fmt::print(trace, "{},{:.2f},ball_{},{:.4f},{:.4f},,\n", k, p.stamp(), p.robot_id(),
                       p.ball_x(), p.ball_y());
          }
        });
      }
      if (statuses) {
        statuses->take([&](const msg::AgentStatus& st) {
          if (!running) return;
          std::string behaviors;
          for (const auto& b : st.behaviors()) {
            behaviors +=
                fmt::format("{}{}:{}:{:.2f}:{}", behaviors.empty() ? "" : " ", b.name().to_string(),
                            b.bound_object().to_string(), b.weight(), b.case_id());
          }
          fmt::print(status_trace, "{},{:.2f},{},{:.3f},{:.3f},{:.3f},{},{}\n", k, st.stamp(),
                     st.robot_id(), st.forward(), st.strafe(), st.turn(),
                     static_cast<int>(st.action()), behaviors);
        });
      }
      game->take([&](const msg::GameState& g) {
        if (g.episode() != row.episode || g.seed() != row.seed) return;
        if (g.phase() == msg::PHASE_RUNNING) running = true;
        if (running && (g.phase() == msg::PHASE_GOAL || g.phase() == msg::PHASE_TIMEOUT)) {
          row.outcome = g.last_event().to_string();
          row.time_s = g.episode_time();
          row.collisions = static_cast<int>(g.collisions());
          ended = true;
        }
      });
      if (!running && Clock::now() - asked > std::chrono::seconds(2)) {
        control.write(reset);  // not heard: ask again
        asked = Clock::now();
      }
      if (std::chrono::duration<double>(Clock::now() - episode_started).count() >
          episode_wall_timeout_s) {
        spdlog::error("episode {} did not end within {} s of wall time", k, episode_wall_timeout_s);
        row.outcome = "aborted";
        ended = true;
      }
    }
    if (trace) std::fflush(trace);
    if (status_trace) std::fflush(status_trace);
    if (!ended) break;
    row.passes = passes.passes();
    for (const auto& j : parallel) {
      row.parallel_in_band_s.push_back(j.in_band_s());
      row.parallel_total_s.push_back(j.total_s());
      row.parallel_at_end.push_back(j.at_end());
    }
    for (const auto& d : scenario.evaluate.defend) {
      const int i = scenario.robot_index(d.robot);
      const Team team = scenario.robots[static_cast<std::size_t>(i)].team;
      const bool scored_against = (row.outcome == "goal" && team != scenario.attacking_team) ||
                                  (row.outcome == "own_goal" && team == scenario.attacking_team);
      row.defended.push_back(!scored_against &&
                             eval::between_attacker_and_goal(last_frame, d, field));
      for (const auto& r : last_frame.robots) {
        spdlog::debug("episode {} {} ends at ({:.2f}, {:.2f}, {:.0f} deg){}", k, r.id, r.pose.x,
                      r.pose.y, r.pose.theta * 180 / 3.14159265358979,
                      r.holding_ball ? " with the ball" : "");
      }
    }
    sim_seconds += row.time_s;
    successes += row.success();
    rows.push_back(row);
    progress.update(k + 1, successes);
    if (row.outcome == "aborted") break;
  }
  msg::SimControl stop;
  stop.request_id(++request);
  stop.command(msg::SIM_SHUTDOWN);
  control.write(stop);
  if (trace) std::fclose(trace);
  if (status_trace) std::fclose(status_trace);

  const eval::Summary summary = eval::summarise(rows, parallel_names, defend_names);
  eval::RunInfo info{scenario.name, seed, sim_seconds,
                     std::chrono::duration<double>(Clock::now() - started).count()};
  eval::write_reports(out, info, rows, summary);
  fmt::print(
      "scenario={} successes={} timeouts={} own_goals={} time_to_goal_mean_s={:.1f} "
      "passes_per_episode={:.2f} collisions_per_episode={:.2f} realtime_factor={:.0f} "
      "report={}/report.json\n",
      scenario.name, summary.successes, summary.timeouts, summary.own_goals,
      summary.time_to_goal_mean_s, summary.passes_per_episode, summary.collisions_per_episode,
      info.wall_seconds > 0 ? info.sim_seconds / info.wall_seconds : 0.0, out);
  for (const std::string& line : eval::judge_lines(summary)) fmt::print("{}\n", line);
  fmt::print("{}\n", eval::summary_line(summary));
  std::fflush(stdout);
  const bool complete = static_cast<int>(rows.size()) == episodes &&
                        (rows.empty() || rows.back().outcome != "aborted");
  if (!complete) {
    // A partial report reads like a whole one but for its episode count: say why it stopped.
    const char* why = contract::shutdown_requested() ? "stopped by a signal" : "an episode hung";
    fmt::print(stderr, "tacit-eval: incomplete, {} of {} episodes ({}); the report covers those\n",
               rows.size(), episodes, why);
  }
  return complete ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  tacit::contract::install_shutdown_handler();
  CLI::App app{"tacit-eval: success rate of a configuration over seeded episodes"};
  std::string scenario, out = "eval", log_level = "warn", trace;
  int episodes = 100;
  long long seed = 1;
  double timeout_s = 120;
  app.add_option("--scenario", scenario, "the scenario the sim bridge runs")->required();
  app.add_option("--episodes", episodes, "how many episodes")->check(CLI::Range(1, 1000000));
  app.add_option("--seed", seed, "run seed (episode k gets a seed derived from it)")
      ->check(CLI::NonNegativeNumber);
  std::vector<std::uint64_t> given_seeds;
  app.add_option("--episode-seed", given_seeds,
                 "run exactly these episode seeds (from a report's rows: a replay)");
  app.add_option("--out", out, "directory for report.json and episodes.csv");
  app.add_option("--episode-wall-timeout-s", timeout_s, "give up on an episode after this");
  app.add_option("--trace", trace, "write every truth frame to this CSV (where everything was)");
  tacit::contract::cli::add_log_level(app, log_level);
  if (auto status = tacit::contract::cli::parse(app, argc, argv, "tacit-eval")) return *status;
  start_logging(log_level, "eval");
  return run_reporting_errors("tacit-eval", [&] {
    return run(scenario, episodes, static_cast<std::uint64_t>(seed), given_seeds, out, timeout_s,
               trace);
  });
}
