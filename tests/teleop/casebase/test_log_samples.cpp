// Training log records -> Table I samples, through the log header's object bindings.

#include <gtest/gtest.h>

#include "log_fixture.hpp"
#include "tacit/casebase/log_samples.hpp"

namespace tacit::casebase {
namespace {

using testing::TempDir;

template <typename F>
std::string build_error(F&& f) {
  try {
    f();
  } catch (const BuildError& e) {
    return e.what();
  }
  return "(no BuildError)";
}

// The fixture's 100 records: rho 150 cm down to 51 cm in 1 cm steps, straight ahead;
// records 10, 20, ... have lost the ball; the last 5 are null commands.
TEST(LogSamples, GetObjectRecordsBecomeSamples) {
  TempDir dir;
  const std::string path = dir.file("get.csv");
  testing::write_get_object_log(path, 100, 10, 5);
  const training::TrainingLog log = training::read_training_log(path);
  LogUse use;
  const auto samples = samples_from_log(log, cbr::Behavior::kGetObject, use);
  EXPECT_EQ(use.records, 100u);
  EXPECT_EQ(use.skipped, 10u);
  EXPECT_EQ(use.used, 90u);
  ASSERT_EQ(samples.size(), 90u);
  EXPECT_EQ(samples[0].inputs.size, 2u);
  EXPECT_DOUBLE_EQ(samples[0].inputs[0], 150);
  EXPECT_DOUBLE_EQ(samples[0].inputs[1], 0);
  EXPECT_DOUBLE_EQ(samples[9].inputs[0], 140);  // record 10 (rho 141) was skipped
  EXPECT_EQ(samples[8].id, 9u);                 // ids are record numbers
  EXPECT_EQ(samples[9].id, 11u);
  EXPECT_EQ(samples[0].output.forward, 1.0);
  EXPECT_EQ(samples.back().output.forward, 0.0);
  EXPECT_NE(use.provenance.find(path + " (robot r2, bindings object=ball, source: test fixture, "
                                       "100 records, 90 used, 10 skipped"),
            std::string::npos)
      << use.provenance;
}

// Hand-worked: each output run keeps one case every 5 cm (the next is exactly 5 away:
// not similar). Forward 1: records 1, 6, ..., 46 (10 cases); forward 0.5: 51, ..., 91
// (9 cases); the null tail is filtered.
TEST(LogSamples, BuildFromOneLog) {
  TempDir dir;
  const std::string path = dir.file("get.csv");
  testing::write_get_object_log(path, 100, 10, 5);
  const std::vector<std::string> paths = {path};
  const BuildReport r = build_from_logs(paths, cbr::Behavior::kGetObject, {});
  const cbr::CaseBase& cb = r.case_base;
  EXPECT_EQ(cb.counts.raw, 90u);
  EXPECT_EQ(cb.counts.filtered, 86u);  // records 96..99 are null, record 100 lost the ball
  EXPECT_EQ(cb.counts.clustered, 19u);
  EXPECT_EQ(cb.counts.conflicts, 0u);
  EXPECT_EQ(r.skipped, 10u);
  ASSERT_EQ(cb.provenance.size(), 1u);
  EXPECT_DOUBLE_EQ(cb.cases[1].inputs[0], 145);
  EXPECT_DOUBLE_EQ(cb.cases[10].inputs[0], 100);
  EXPECT_EQ(cb.cases[10].output.forward, 0.5);
  EXPECT_EQ(cb.cases[10].id, 51u);
}

std::vector<std::uint64_t> ids(const cbr::CaseBase& cb, bool conflicts_only = false) {
  std::vector<std::uint64_t> out;
  for (const auto& c : cb.cases) {
    if (!conflicts_only || c.review == cbr::ReviewFlag::kConflictUnreviewed) out.push_back(c.id);
  }
  return out;
}

// Log a: 20 records, rho 150..131, forward 1 above 140 and 0.5 from 140 down.
// Log b: 40 records, rho 150..111, forward 1 above 130 and 0.5 from 130 down.
// a then b (ids a: 1..20, b: 21..60): a's representatives 150, 145 (f 1), 140, 135 (f 0.5)
// stay; b's f=1 cases at 140 and 135 collide with them and become conflicts (31, 36), both
// sides marked (11, 16 too); b's cases from 130 down are new. b then a (b: 1..40, a: 41..60):
// now a's f=0.5 cases at 140 and 135 are the later side (51, 56, against b's 11, 16), and
// a's 134..131 go, taken by b's 130 (same output, 4 cm or less away).
TEST(LogSamples, LogsAreClusteredInTheOrderGiven) {
  TempDir dir;
  const std::string a = dir.file("a.csv"), b = dir.file("b.csv");
  testing::write_get_object_log(a, 20);
  testing::write_get_object_log(b, 40);
  using Ids = std::vector<std::uint64_t>;
  const std::vector<std::string> ab = {a, b}, ba = {b, a};
  const BuildReport r_ab = build_from_logs(ab, cbr::Behavior::kGetObject, {});
  EXPECT_EQ(r_ab.case_base.counts.raw, 60u);
  EXPECT_EQ(ids(r_ab.case_base), (Ids{1, 6, 11, 16, 31, 36, 41, 46, 51, 56}));
  EXPECT_EQ(ids(r_ab.case_base, true), (Ids{11, 16, 31, 36}));
  ASSERT_EQ(r_ab.case_base.provenance.size(), 2u);
  EXPECT_EQ(r_ab.case_base.provenance[0].rfind(a, 0), 0u);

  const BuildReport r_ba = build_from_logs(ba, cbr::Behavior::kGetObject, {});
  EXPECT_EQ(ids(r_ba.case_base), (Ids{1, 6, 11, 16, 21, 26, 31, 36, 51, 56}));
  EXPECT_EQ(ids(r_ba.case_base, true), (Ids{11, 16, 51, 56}));
  EXPECT_EQ(r_ba.case_base.cases[8].conflicts_with, (Ids{11}));
  EXPECT_EQ(r_ba.case_base.cases[9].conflicts_with, (Ids{16}));
  EXPECT_EQ(r_ba.case_base.provenance[0].rfind(b, 0), 0u);
}

TEST(LogSamples, WrongBehaviourIsAnError) {
  TempDir dir;
  const std::string path = dir.file("get.csv");
  testing::write_get_object_log(path, 10);
  const auto log = training::read_training_log(path);
  EXPECT_EQ(build_error([&] { resolve_bindings(log, cbr::Behavior::kAvoidObject); }),
            path + ": the log is for behavior 'get_object', not 'avoid_object'");
}

TEST(LogSamples, MissingAndUnknownBindings) {
  TempDir dir;
  const std::string defend = dir.file("defend.csv");
  {
    training::TrainingLogWriter w(defend,
                                  testing::header("defend_object", {{"object1", "own_goal"}}));
  }
  EXPECT_EQ(build_error([&] {
              resolve_bindings(training::read_training_log(defend), cbr::Behavior::kDefendObject);
            }),
            defend +
                ": defend_object needs the binding object2=<ball, nearest_teammate, "
                "nearest_opponent, own_goal, enemy_goal> in the log header");
  const std::string get = dir.file("get.csv");
  { training::TrainingLogWriter w(get, testing::header("get_object", {{"object", "goal"}})); }
  EXPECT_EQ(build_error([&] {
              resolve_bindings(training::read_training_log(get), cbr::Behavior::kGetObject);
            }),
            get +
                ": binding object=goal: unknown object (one of ball, nearest_teammate, "
                "nearest_opponent, own_goal, enemy_goal)");
}

TEST(LogSamples, MoveInParallelDefendAndSidelineBindings) {
  TempDir dir;
  training::TrainingRecord r;
  r.seq = 1;
  r.robot = {0.1, -0.2, 0};
  r.sideline_ref_rad = kPi;
  r.nearest_teammate = {true, 0.6, 0.3};
  r.own_goal = {true, -1.0, 0.0};
  r.nearest_opponent = {true, 0.4, -0.5};
  r.forward = 0.5;

  const std::string par = dir.file("par.csv");
  {
    training::TrainingLogWriter w(
        par, testing::header("move_in_parallel", {{"object", "nearest_teammate"}}));
    w.append(r);
  }
  LogUse use;
  auto s = samples_from_log(training::read_training_log(par), cbr::Behavior::kMoveInParallel, use);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].inputs[0], -180);  // 180 deg wraps to -180
  EXPECT_DOUBLE_EQ(s[0].inputs[1], 50);
  EXPECT_DOUBLE_EQ(s[0].inputs[2], 50);

  const std::string def = dir.file("def.csv");
  {
    training::TrainingLogWriter w(
        def, testing::header("defend_object",
                             {{"object1", "own_goal"}, {"object2", "nearest_opponent"}}));
    w.append(r);
    r.seq = 2;
    r.nearest_opponent.valid = false;  // the attacker is lost: skipped
    w.append(r);
  }
  use = {};
  s = samples_from_log(training::read_training_log(def), cbr::Behavior::kDefendObject, use);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(use.skipped, 1u);
  EXPECT_DOUBLE_EQ(s[0].inputs[0], -110);
  EXPECT_DOUBLE_EQ(s[0].inputs[1], 20);
  EXPECT_DOUBLE_EQ(s[0].inputs[2], 30);
  EXPECT_DOUBLE_EQ(s[0].inputs[3], -30);

  const std::string side = dir.file("side.csv");
  {
    training::TrainingLogWriter w(side, testing::header("go_sideline", {}));
    r.seq = 1;
    w.append(r);
  }
  use = {};
  s = samples_from_log(training::read_training_log(side), cbr::Behavior::kGoSideline, use);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].inputs[0], -180);
  EXPECT_DOUBLE_EQ(s[0].inputs[1], -20);
}

// command_lag_s pairs each command with the perception of the record that long before it in
// the same episode: the fixture's robot moves 1 cm a record (rho 150, 149, ...), so with a
// 0.3 s lag the command of record 4 gets record 1's rho 150; the first 3 records of each
// episode have no earlier perception and are no samples, nor is one whose earlier record
// lost the ball.
TEST(LogSamples, CommandLagPairsACommandWithTheEarlierPerception) {
  TempDir dir;
  const std::string path = dir.file("lag.csv");
  {
    training::TrainingLogWriter w(path, testing::header("get_object", {{"object", "ball"}}));
    for (int i = 0; i < 12; ++i) {
      training::TrainingRecord r;
      r.seq = static_cast<std::uint64_t>(i + 1);
      r.episode = i < 8 ? 1 : 2;
      r.stamp_s = 0.1 * ((i < 8 ? i : i - 8) + 1);
      r.robot = {-0.5 + 0.01 * i, 0, 0};
      r.ball = {i != 1, 1.0, 0.0};  // record 2 lost the ball
      r.forward = 0.01 * (i + 1);   // record n says 0.0n
      w.append(r);
    }
  }
  const training::TrainingLog log = training::read_training_log(path);
  LogUse use;
  const auto s =
      samples_from_log(log, cbr::Behavior::kGetObject, use, 1, LogFilter{.command_lag_s = 0.3});
  // Episode 1: records 4..8 answer 1..5, but record 5's perception (record 2) lost the ball.
  // Episode 2: records 12 answers 9.
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(use.unpaired, 6u);
  EXPECT_EQ(use.skipped, 7u);
  EXPECT_EQ(s[0].id, 4u);
  EXPECT_DOUBLE_EQ(s[0].inputs[0], 150);  // record 1's
  EXPECT_DOUBLE_EQ(s[0].output.forward, 0.04);
  EXPECT_EQ(s[1].id, 6u);
  EXPECT_DOUBLE_EQ(s[1].inputs[0], 148);  // record 3's
  EXPECT_EQ(s[4].id, 12u);
  EXPECT_DOUBLE_EQ(s[4].inputs[0], 142);  // record 9's, not episode 1's
  EXPECT_DOUBLE_EQ(s[4].output.forward, 0.12);
  EXPECT_NE(use.provenance.find("each command paired with the perception 0.3 s before it (6 "
                                "without one)"),
            std::string::npos)
      << use.provenance;
}

}  // namespace
}  // namespace tacit::casebase
