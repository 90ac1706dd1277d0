#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tacit/eval/report.hpp"

namespace tacit::eval {
namespace {

std::vector<EpisodeRow> rows() {
  return {{0, 11, "goal", 10.0, 1, 2},
          {1, 12, "timeout", 60.0, 0, 5},
          {2, 13, "goal", 20.0, 2, 0},
          {3, 14, "own_goal", 5.0, 0, 1},
          {4, 15, "goal", 40.0, 0, 3}};
}

TEST(EvalReport, SummaryAgreesWithItsRows) {
  const Summary s = summarise(rows());
  EXPECT_EQ(s.episodes, 5);
  EXPECT_EQ(s.successes, 3);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.6);
  EXPECT_DOUBLE_EQ(s.time_to_goal_mean_s, (10.0 + 20.0 + 40.0) / 3);
  EXPECT_DOUBLE_EQ(s.time_to_goal_median_s, 20.0);
  EXPECT_DOUBLE_EQ(s.passes_per_episode, 3.0 / 5);
  EXPECT_DOUBLE_EQ(s.collisions_per_episode, 11.0 / 5);
  EXPECT_EQ(s.timeouts, 1);
  EXPECT_EQ(s.own_goals, 1);
  EXPECT_LT(s.ci95.lo, 0.6);
  EXPECT_GT(s.ci95.hi, 0.6);
}

TEST(EvalReport, WilsonIntervalMatchesKnownValues) {
  // 90 of 100: the Wilson 95 % interval is about [0.826, 0.945].
  const Interval i = wilson_interval(90, 100);
  EXPECT_NEAR(i.lo, 0.8256, 1e-3);
  EXPECT_NEAR(i.hi, 0.9448, 1e-3);
  const Interval all = wilson_interval(20, 20);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  EXPECT_LT(all.lo, 1.0);
  const Interval none = wilson_interval(0, 0);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_DOUBLE_EQ(none.hi, 1.0);
}

TEST(EvalReport, FilesCarryTheSameNumbersAsTheSummary) {
  const auto dir = std::filesystem::temp_directory_path() / "tacit_eval_report_test";
  std::filesystem::remove_all(dir);
  const Summary s = summarise(rows());
  write_reports(dir.string(), {"test", 7, 135.0, 1.5}, rows(), s);
  std::ifstream csv(dir / "episodes.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "episode,seed,outcome,time_s,passes,collisions");
  int n = 0, goals = 0;
  while (std::getline(csv, line)) {
    ++n;
    goals += line.find(",goal,") != std::string::npos;
  }
  EXPECT_EQ(n, s.episodes);
  EXPECT_EQ(goals, s.successes);
  std::stringstream json;
  json << std::ifstream(dir / "report.json").rdbuf();
  EXPECT_NE(json.str().find("\"success_rate\": 0.6"), std::string::npos) << json.str();
  EXPECT_NE(json.str().find("\"episodes\": 5"), std::string::npos);
  char expected[96];
  std::snprintf(expected, sizeof expected, "success_rate=0.600 ci95=%.3f,%.3f episodes=5",
                s.ci95.lo, s.ci95.hi);
  EXPECT_EQ(summary_line(s), expected);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tacit::eval
