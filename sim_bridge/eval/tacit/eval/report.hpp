#pragma once
// An evaluation's numbers: per-episode rows and the summary computed from them (success
// rate with its Wilson 95 % interval, time to goal, passes, collisions). DDS-free.

#include <cstdint>
#include <string>
#include <vector>

namespace tacit::eval {

struct EpisodeRow {
  std::uint32_t episode = 0;
  std::uint64_t seed = 0;
  std::string outcome;  // goal, own_goal, timeout, reset, aborted
  double time_s = 0;    // sim time the episode lasted
  int passes = 0;       // completed passes between teammates of the attacking team
  int collisions = 0;   // robot-robot contacts begun
  // One entry per `evaluate: parallel` spec of the scenario, in its order.
  std::vector<double> parallel_in_band_s;  // sim time within the band
  std::vector<double> parallel_total_s;    // sim time judged
  std::vector<bool> parallel_at_end;       // within the band on the last frame
  // One entry per `evaluate: defend` spec: ended between the attacker and its goal (an
  // episode that ends in a goal against the defender's team counts as not defended).
  std::vector<bool> defended;
  bool success() const { return outcome == "goal"; }
};

struct Interval {
  double lo = 0;
  double hi = 0;
};

// Wilson score interval for k successes in n trials (z = 1.96 for 95 %).
Interval wilson_interval(int successes, int trials, double z = 1.959963984540054);

struct Summary {
  int episodes = 0;
  int successes = 0;
  double success_rate = 0;
  Interval ci95;
  double time_to_goal_mean_s = 0;  // over successful episodes (0 if none)
  double time_to_goal_median_s = 0;
  double passes_per_episode = 0;
  double collisions_per_episode = 0;
  int timeouts = 0;
  int own_goals = 0;
  struct Parallel {
    std::string name;             // "<robot>~<reference>"
    double in_band_fraction = 0;  // time-weighted over every episode
    int at_end = 0;               // episodes ending within the band
    Interval at_end_ci95;
    int goal_and_at_end = 0;  // test 1: the goal is scored and the robot ends in band
    Interval goal_and_at_end_ci95;
  };
  struct Defend {
    std::string name;  // the defender
    int defended = 0;
    Interval ci95;
  };
  std::vector<Parallel> parallel;
  std::vector<Defend> defend;
};

// `parallel_names` / `defend_names` label the rows' per-spec entries (rows must have that many).
Summary summarise(const std::vector<EpisodeRow>& rows,
                  const std::vector<std::string>& parallel_names = {},
                  const std::vector<std::string>& defend_names = {});

struct RunInfo {
  std::string scenario;
  std::uint64_t seed = 0;
  double sim_seconds = 0;
  double wall_seconds = 0;
};

// Writes report.json and episodes.csv into `dir` (created if needed), atomically (tmp +
// rename). Throws std::runtime_error naming the file on failure.
void write_reports(const std::string& dir, const RunInfo& run, const std::vector<EpisodeRow>& rows,
                   const Summary& summary);

// The last line of `deploy/tacit eval`: "success_rate=<x> ci95=<lo>,<hi> episodes=<n>".
std::string summary_line(const Summary& s);

// One line per behaviour judged, e.g. "parallel r1~r2 in_band=0.85 at_end=0.90 ci95=...".
std::vector<std::string> judge_lines(const Summary& s);

}  // namespace tacit::eval
