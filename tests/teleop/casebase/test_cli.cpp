// tacit-casebase end to end: logs written by TrainingLogWriter -> build -> stats/show ->
// review; and bad input -> exit 2 with one line on stderr.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "log_fixture.hpp"
#include "tacit/cbr/case_base.hpp"

namespace tacit::casebase {
namespace {

using testing::TempDir;

struct CliResult {
  int code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CasebaseCli : public ::testing::Test {
 protected:
  CliResult run(const std::string& args, const std::string& stdin_path = "/dev/null") {
    const std::string out = dir_.file("stdout"), err = dir_.file("stderr");
    const std::string cmd =
        std::string(TACIT_CASEBASE_EXE) + " " + args + " <" + stdin_path + " >" + out + " 2>" + err;
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  // Bad input: exit 2 and exactly one line on stderr, naming the problem.
  void expect_bad_input(const std::string& args, const std::string& problem) {
    const CliResult r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("tacit-casebase: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(problem), std::string::npos) << args << "\n" << r.err;
  }
  TempDir dir_;
};

TEST_F(CasebaseCli, Help) {
  const CliResult r = run("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* word : {"build", "review", "show", "stats", "--log-level"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word << "\n" << r.out;
  }
  const CliResult b = run("build --help");
  EXPECT_EQ(b.code, 0);
  EXPECT_NE(b.out.find("--input-threshold"), std::string::npos) << b.out;
}

TEST_F(CasebaseCli, BuildStatsShowReview) {
  const std::string log1 = dir_.file("get1.csv"), log2 = dir_.file("get2.csv");
  testing::write_get_object_log(log1, 100, 10, 5);
  testing::write_get_object_log(log2, 40);
  const std::string out = dir_.file("casebases/get_object.csv");  // directory created

  CliResult r = run("build --behavior get_object " + log1 + " " + log2 + " -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("behavior=get_object raw=130 filtered=126 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("skipped=10 out=" + out), std::string::npos) << r.out;

  const cbr::CaseBase cb = cbr::read_case_base(out);
  EXPECT_EQ(cb.behavior, cbr::Behavior::kGetObject);
  EXPECT_EQ(cb.counts.raw, 130u);
  EXPECT_EQ(cb.counts.clustered, cb.cases.size());
  EXPECT_GT(cb.counts.conflicts, 0u);
  ASSERT_EQ(cb.provenance.size(), 2u);
  EXPECT_EQ(cb.provenance[0].rfind(log1 + " (robot r2", 0), 0u) << cb.provenance[0];
  EXPECT_NE(r.out.find("clustered=" + std::to_string(cb.cases.size())), std::string::npos);

  r = run("stats " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("raw: 130\nafter filtering: 126\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("input O_rho: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("input O_theta: 0 .. 0 deg, angle (scale 1)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("log: " + log2), std::string::npos) << r.out;

  r = run("show " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("O_rho cm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("conflict-unreviewed"), std::string::npos) << r.out;

  // Without a terminal and without --policy, review refuses rather than guessing.
  {
    const CliResult refused = run("review " + out);
    EXPECT_EQ(refused.code, 2);
    EXPECT_NE(refused.err.find("stdin is not a terminal"), std::string::npos) << refused.err;
  }
  const std::size_t conflicts = cb.count(cbr::ReviewFlag::kConflictUnreviewed);
  r = run("review " + out + " --policy drop-all");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("kept=0 dropped=" + std::to_string(conflicts) + " unreviewed=0"),
            std::string::npos)
      << r.out;
  const cbr::CaseBase reviewed = cbr::read_case_base(out);
  EXPECT_EQ(reviewed.cases.size(), cb.cases.size() - conflicts);
  EXPECT_EQ(reviewed.reviewed_dropped, conflicts);
  EXPECT_EQ(reviewed.count(cbr::ReviewFlag::kConflictUnreviewed), 0u);
}

// show and stats are read by a person: numbers at most 3 decimals (the file keeps every digit,
// and angles stored in degrees read -1.1899999999999977), actions by name.
TEST_F(CasebaseCli, ShowAndStatsPrintNumbersAPersonReads) {
  const std::string cb = dir_.file("cb.csv");
  std::ofstream(cb) << "# tacit case-base v1\n# behavior: get_object\n"
                       "# input: O_rho unit=cm angle=no scale=10\n"
                       "# input: O_theta unit=deg angle=yes scale=1\n"
                       "# thresholds: input=5 output=0.25 null_epsilon=0.05\n"
                       "# counts: raw=2 filtered=2 clustered=2 conflicts=0\n"
                       "# reviewed: kept=0 dropped=0\n"
                       "id,O_rho,O_theta,forward,strafe,turn,action,review,conflicts_with\n"
                       "1,117.92,-1.1899999999999977,0.814,0,0.35,0,ok,-\n"
                       "2,19,58.52000000000001,1,0,-0.0001,1,ok,-\n";
  CliResult r = run("show " + cb);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find("0000"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("9999"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("-0 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("117.92        -1.19    0.814"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("58.52        1       0     0    kick"), std::string::npos) << r.out;
  r = run("stats " + cb);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("input O_theta: -1.19 .. 58.52 deg"), std::string::npos) << r.out;
}

TEST_F(CasebaseCli, BuildOptionsReachTheFile) {
  const std::string log = dir_.file("get.csv");
  testing::write_get_object_log(log, 60);
  const std::string out = dir_.file("cb.csv");
  const CliResult r = run("--log-level warn build --behavior get_object " + log + " -o " + out +
                          " --input-threshold 10 --output-threshold 0.6 --scale O_theta=0.5");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // nothing to warn about
  const cbr::CaseBase cb = cbr::read_case_base(out);
  EXPECT_EQ(cb.thresholds.input, 10);
  EXPECT_EQ(cb.thresholds.output, 0.6);
  EXPECT_EQ(cb.inputs[1].scale, 0.5);
  // 60 cm of travel, one case per 10 cm, and the 1 -> 0.5 change is below 0.6.
  EXPECT_EQ(cb.cases.size(), 6u);
}

TEST_F(CasebaseCli, BadInputIsOneLineAndExitTwo) {
  const std::string log = dir_.file("get.csv");
  testing::write_get_object_log(log, 30);
  const std::string out = dir_.file("cb.csv");
  expect_bad_input("", "A subcommand is required");
  expect_bad_input("frobnicate", "frobnicate");
  expect_bad_input("build --behavior get_object " + log, "--output is required");
  expect_bad_input("build --behavior kick_ball " + log + " -o " + out,
                   "--behavior kick_ball: unknown (one of get_object, avoid_object");
  expect_bad_input("build --behavior avoid_object " + log + " -o " + out,
                   log + ": the log is for behavior 'get_object', not 'avoid_object'");
  expect_bad_input("build --behavior get_object " + dir_.file("missing.csv") + " -o " + out,
                   "missing.csv");
  expect_bad_input("build --behavior get_object " + log + " -o " + out + " --scale O_phi=2",
                   "--scale O_phi=2: expected NAME=VALUE with NAME one of O_rho, O_theta");
  expect_bad_input("build --behavior get_object " + log + " -o " + out + " --scale O_rho=-1",
                   "VALUE must be in [0.001, 1e+06]");
  // A scale the case-base reader would refuse is refused before building.
  expect_bad_input("build --behavior get_object " + log + " -o " + out + " --scale O_rho=1e-300",
                   "VALUE must be in [0.001, 1e+06]");
  expect_bad_input("build --behavior get_object " + log + " -o " + out + " --input-threshold 0",
                   "input-threshold");
  expect_bad_input("--log-level loud stats " + out, "loud");

  // A log that is not a training log.
  const std::string junk = dir_.file("junk.csv");
  std::ofstream(junk) << "hello\n";
  expect_bad_input("build --behavior get_object " + junk + " -o " + out, junk);
  // A log whose bound object is never seen: nothing to build.
  const std::string lost = dir_.file("lost.csv");
  testing::write_get_object_log(lost, 5, 1);
  expect_bad_input("build --behavior get_object " + lost + " -o " + out, "no cases for get_object");
  EXPECT_FALSE(std::filesystem::exists(out));

  // Malformed case-bases name the file and line.
  const std::string bad = dir_.file("bad.csv");
  std::ofstream(bad) << "# tacit case-base v1\n# behavior: get_object\n# input: O_rho unit=m\n";
  expect_bad_input("stats " + bad, bad + ":3: input O_rho: unit must be unit=cm");
  expect_bad_input("show " + bad, bad + ":3:");
  expect_bad_input("review " + bad + " --policy keep-all", bad + ":3:");
  expect_bad_input("review " + bad + " --policy keep-some", "keep-some");
  expect_bad_input("show " + dir_.file("none.csv"), "none.csv: cannot open");
}

}  // namespace
}  // namespace tacit::casebase
