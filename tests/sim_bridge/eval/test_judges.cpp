// The behaviour judges of tacit-eval on hand-made truth frames, and the report's judged
// numbers against its rows.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tacit/eval/judges.hpp"
#include "tacit/eval/report.hpp"

namespace tacit::eval {
namespace {

TruthFrame frame(double t, std::vector<RobotState> robots) { return {t, std::move(robots)}; }

RobotState blue(const std::string& id, double x, double y, bool ball = false) {
  return {id, Team::kBlue, {x, y, 0}, ball};
}
RobotState yellow(const std::string& id, double x, double y, bool ball = false) {
  return {id, Team::kYellow, {x, y, 0}, ball};
}

TEST(ParallelJudge, WeighsEachFrameByTheTimeSinceThePreviousOne) {
  ParallelJudge judge({.robot = "r1", .reference = "r2", .distance_m = 0.6, .tolerance_m = 0.15});
  judge.on_frame(frame(0.0, {blue("r1", 0, 0.6), blue("r2", 0, 0)}));    // in band (no time yet)
  judge.on_frame(frame(0.1, {blue("r1", 0, 0.6), blue("r2", 0, 0)}));    // in: +0.1
  judge.on_frame(frame(0.2, {blue("r1", 0, 1.0), blue("r2", 0, 0)}));    // out: 0.4 off
  judge.on_frame(frame(0.5, {blue("r1", 0.3, 0.4), blue("r2", 0, 0)}));  // in (0.5): +0.3
  EXPECT_NEAR(judge.total_s(), 0.5, 1e-12);
  EXPECT_NEAR(judge.in_band_s(), 0.4, 1e-12);
  EXPECT_NEAR(judge.fraction(), 0.8, 1e-12);
  EXPECT_TRUE(judge.at_end());
  judge.on_frame(frame(0.6, {blue("r1", 0, 0.2), blue("r2", 0, 0)}));
  EXPECT_FALSE(judge.at_end());
  judge.reset();
  EXPECT_EQ(judge.total_s(), 0.0);
  EXPECT_FALSE(judge.at_end());
}

TEST(ParallelJudge, ToleranceIsInclusiveAndAMissingRobotIsOutOfBand) {
  ParallelJudge judge({.robot = "r1", .reference = "r2", .distance_m = 0.5, .tolerance_m = 0.25});
  EXPECT_TRUE(judge.in_band(frame(0, {blue("r1", 0.75, 0), blue("r2", 0, 0)})));
  EXPECT_FALSE(judge.in_band(frame(0, {blue("r1", 0.76, 0), blue("r2", 0, 0)})));
  EXPECT_FALSE(judge.in_band(frame(0, {blue("r1", 0.5, 0)})));
}

TEST(DefendJudge, BetweenTheAttackerAndTheOwnGoal) {
  const FieldModel field = FieldModel::standard();
  const Vec2 goal = field.own_goal(Team::kYellow);  // yellow defends +x
  ASSERT_GT(goal.x, 0);
  const sim::DefendEvaluation spec{.robot = "r3", .tolerance_m = 0.15};
  // On the segment from the goal to the attacker.
  EXPECT_TRUE(between_attacker_and_goal(frame(0, {yellow("r3", 0.5 * goal.x, 0), blue("r2", 0, 0)}),
                                        spec, field));
  // Off to the side by more than the tolerance.
  EXPECT_FALSE(between_attacker_and_goal(
      frame(0, {yellow("r3", 0.5 * goal.x, 0.2), blue("r2", 0, 0)}), spec, field));
  // Behind the attacker (further from the goal).
  EXPECT_FALSE(
      between_attacker_and_goal(frame(0, {yellow("r3", -0.3, 0), blue("r2", 0, 0)}), spec, field));
  // No attacker at all.
  EXPECT_FALSE(between_attacker_and_goal(frame(0, {yellow("r3", 0.5, 0)}), spec, field));
}

TEST(DefendJudge, TheAttackerIsTheBallHolderElseTheOneNearestTheGoal) {
  const FieldModel field = FieldModel::standard();
  const RobotState d = yellow("r3", 0.6, 0);
  const TruthFrame holder = frame(0, {d, blue("r1", 0.8, 0.3), blue("r2", -0.5, 0, true)});
  EXPECT_EQ(attacker_of(holder, d, field)->id, "r2");
  const TruthFrame none = frame(0, {d, blue("r1", 0.8, 0.3), blue("r2", -0.5, 0)});
  EXPECT_EQ(attacker_of(none, d, field)->id, "r1");
  // Standing between r2 (holding the ball) and the goal defends, even though r1 is nearer it.
  const sim::DefendEvaluation spec{.robot = "r3", .tolerance_m = 0.15};
  EXPECT_TRUE(between_attacker_and_goal(holder, spec, field));
}

EpisodeRow judged(std::uint32_t k, const std::string& outcome, double in_s, double total_s,
                  bool at_end, bool defended) {
  EpisodeRow r{k, 100 + k, outcome, total_s, 0, 0};
  r.parallel_in_band_s = {in_s};
  r.parallel_total_s = {total_s};
  r.parallel_at_end = {at_end};
  r.defended = {defended};
  return r;
}

TEST(EvalReport, JudgedNumbersAgreeWithTheRows) {
  const std::vector<EpisodeRow> rows = {
      judged(0, "goal", 8, 10, true, false), judged(1, "timeout", 3, 20, false, true),
      judged(2, "goal", 5, 10, false, true), judged(3, "timeout", 10, 10, true, true)};
  const Summary s = summarise(rows, {"r1~r2"}, {"r3"});
  ASSERT_EQ(s.parallel.size(), 1u);
  EXPECT_DOUBLE_EQ(s.parallel[0].in_band_fraction, 26.0 / 50.0);  // time-weighted
  EXPECT_EQ(s.parallel[0].at_end, 2);
  EXPECT_EQ(s.parallel[0].goal_and_at_end, 1);
  ASSERT_EQ(s.defend.size(), 1u);
  EXPECT_EQ(s.defend[0].defended, 3);
  EXPECT_LT(s.defend[0].ci95.lo, 0.75);
  EXPECT_GT(s.defend[0].ci95.hi, 0.75);
  const std::vector<std::string> lines = judge_lines(s);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("parallel r1~r2 in_band=0.520 at_end=0.500"), std::string::npos)
      << lines[0];
  EXPECT_NE(lines[1].find("defend r3 defended=0.750"), std::string::npos) << lines[1];

  const auto dir =
      std::filesystem::temp_directory_path() / ("tacit_judged_" + std::to_string(::getpid()));
  write_reports(dir.string(), {"unit", 1, 50, 1}, rows, s);
  std::ifstream csv(dir / "episodes.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header,
            "episode,seed,outcome,time_s,passes,collisions,parallel_in_band_s:r1~r2,"
            "parallel_total_s:r1~r2,parallel_at_end:r1~r2,defended:r3");
  EXPECT_EQ(first, "0,100,goal,10,0,0,8,10,1,0");
  std::stringstream json;
  json << std::ifstream(dir / "report.json").rdbuf();
  EXPECT_NE(json.str().find("\"defended\": 3"), std::string::npos) << json.str();
  EXPECT_NE(json.str().find("\"in_band_fraction\": 0.52"), std::string::npos) << json.str();
  std::filesystem::remove_all(dir);
}

TEST(EvalReport, RowsWithoutTheJudgesAreRejected) {
  EXPECT_THROW(summarise({EpisodeRow{0, 1, "goal", 1, 0, 0}}, {"r1~r2"}, {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace tacit::eval
