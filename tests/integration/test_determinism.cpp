// Lockstep runs are a function of the seed alone, whatever the load: an agent waits for the
// very samples it needs (each teammate's pose of the previous tick), not for a while. Lost
// team poses (best effort; a loaded machine loses or delays some) make a run slower, never
// different.

#include <gtest/gtest.h>

#include "launch_run.hpp"
#include "process.hpp"

namespace tacit::testing {
namespace {

using namespace std::chrono_literals;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Determinism, LostTeamPosesDoNotChangeALockstepRun) {
  LaunchRun run;
  std::string results[2], logs[2];
  for (int drop = 0; drop < 2; ++drop) {
    const std::string report = run.dir + "/report" + std::to_string(drop) + ".json";
    const std::string log = run.dir + "/launch" + std::to_string(drop) + ".log";
    auto env = run.env();
    // Every 7th tick's pose of every robot goes missing (before: r1 and r2 waited 250 ms for
    // it, then played on with the pose of the tick before, and the episodes changed).
    if (drop) env["TACIT_TEST_DROP_POSE_EVERY"] = "7";
    ChildProcess launch(
        {deploy_dir() + "/tacit", "launch", deploy_dir() + "/scenarios/test2_detections.yaml",
         "--episodes", "2", "--seed", "4", "--report", report},
        env, log);
    const auto code = launch.wait_for(120s);
    logs[drop] = read_file(log);
    ASSERT_TRUE(code) << logs[drop];
    ASSERT_EQ(*code, 0) << logs[drop];
    const std::string json = read_file(report);
    ASSERT_NE(json.find("\"results\""), std::string::npos) << json;
    results[drop] = json.substr(json.find("\"results\""));  // not the wall time
  }
  EXPECT_EQ(results[0], results[1]);
  // The poses were really lost, and no agent played on without one.
  EXPECT_EQ(count(logs[1], "poses left out"), 3) << logs[1];
  EXPECT_EQ(count(logs[1], " 0 poses left out"), 0) << logs[1];
  for (const auto& log : logs) EXPECT_EQ(count(log, "waits run out: 0 "), 3) << log;
}

}  // namespace
}  // namespace tacit::testing
