// End to end: `deploy/tacit launch` starts the sim bridge and one agent process per robot,
// they talk DDS on this machine only, the episode ends, and every process exits.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "launch_run.hpp"
#include "process.hpp"
#include "stand_in_agent.hpp"
#include "tacit/contract/dds.hpp"

namespace tacit::testing {
namespace {

namespace topics = tacit::contract::topics;
using namespace std::chrono_literals;

TEST(Launch, ThreeRobotLockstepEpisodeEndsAndEveryProcessExits) {
  LaunchRun run;
  contract::Participant observer({.name = "test_observer", .domain_id = run.domain});
  auto statuses = observer.reader(topics::kAgentStatus);
  auto poses = observer.reader(topics::kTeamPose);
  const std::string report = run.dir + "/report.json";
  auto launch = run.launch("smoke3.yaml", {"--report", report});

  std::set<std::string> posed, reported;
  std::map<std::string, int> max_teammates;
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (launch->running() && std::chrono::steady_clock::now() < deadline) {
    statuses->take([&](const msg::AgentStatus& s) {
      reported.insert(s.robot_id());
      max_teammates[s.robot_id()] = std::max<int>(max_teammates[s.robot_id()], s.teammates_known());
    });
    poses->take([&](const msg::PoseEstimate& p) { posed.insert(p.robot_id()); });
    std::this_thread::sleep_for(5ms);
  }
  const auto code = launch->wait_for(1s);
  ASSERT_TRUE(code) << "launch did not finish\n" << run.log();
  EXPECT_EQ(*code, 0) << run.log();
  EXPECT_EQ(posed, (std::set<std::string>{"r1", "r2", "r3"})) << run.log();
  EXPECT_EQ(reported, (std::set<std::string>{"r1", "r2", "r3"}));
  // r1 and r2 are teammates: each must have had the other in its world model.
  EXPECT_GE(max_teammates["r1"], 1);
  EXPECT_GE(max_teammates["r2"], 1);
  EXPECT_EQ(max_teammates["r3"], 0);  // alone in its team
  const std::string json = read_file(report);
  EXPECT_NE(json.find("\"episodes\": 1"), std::string::npos) << json;
  EXPECT_EQ(processes_left_with_env(run.domain_entry()), "") << "a process outlived the launch";
}

TEST(Launch, InvalidSamplesAreRejectedCountedAndNeverActedOn) {
  LaunchRun run;
  contract::Participant hostile({.name = "test_hostile", .domain_id = run.domain});
  auto fake_pose = hostile.writer(topics::kTeamPose);
  auto fake_cmd = hostile.writer(topics::kCommand, "r1");
  auto statuses = hostile.reader(topics::kAgentStatus);
  const std::string report = run.dir + "/report.json";
  // Several episodes, so the run outlasts the hostile participant's discovery.
  auto launch = run.launch("smoke3.yaml", {"--report", report, "--episodes", "5"});

  msg::PoseEstimate bad_pose;
  bad_pose.robot_id("r9");
  bad_pose.team(msg::TEAM_BLUE);
  bad_pose.pose().x(std::nan(""));
  msg::MotionCommand bad_cmd;
  bad_cmd.robot_id("r1");
  bad_cmd.forward(std::numeric_limits<float>::infinity());
  std::uint32_t rejected_by_r1 = 0;
  int max_teammates_r1 = 0;
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (launch->running() && std::chrono::steady_clock::now() < deadline) {
    fake_pose.write(bad_pose);
    fake_cmd.write(bad_cmd);
    statuses->take([&](const msg::AgentStatus& st) {
      if (st.robot_id() != "r1") return;
      rejected_by_r1 = std::max(rejected_by_r1, st.rejected_samples());
      max_teammates_r1 = std::max<int>(max_teammates_r1, st.teammates_known());
    });
    std::this_thread::sleep_for(2ms);
  }
  const auto code = launch->wait_for(1s);
  ASSERT_TRUE(code) << run.log();
  EXPECT_EQ(*code, 0) << run.log();
  EXPECT_GT(rejected_by_r1, 0u) << "r1 never counted the NaN poses";
  EXPECT_LE(max_teammates_r1, 1) << "the NaN robot r9 entered r1's world model";
  const std::string json = read_file(report);
  const auto at = json.find("\"rejected_samples\": ");
  ASSERT_NE(at, std::string::npos) << json;
  EXPECT_GT(std::stoll(json.substr(at + 20)), 0) << "the sim never counted the bad commands";
}

// In lockstep the sim waits for every robot's answer to a tick. An answer out of range is
// rejected and counted, never acted on, but it is the robot's answer: the robot stands for
// that tick and the run goes on (it used to wait for a valid answer for ever). The test plays
// r1's agent itself and answers every tick with forward = 1.5.
TEST(Launch, AnOutOfRangeLockstepAnswerStandsTheRobotAndTheRunGoesOn) {
  LaunchRun run;
  contract::Participant agent({.name = "test_r1", .domain_id = run.domain});
  StandInAgent r1(agent, "r1");
  auto truth = agent.reader(topics::kSimTruth);
  ChildProcess sim({build_dir() + "/bin/tacit-sim", "--scenario",
                    deploy_dir() + "/scenarios/eval_get_object.yaml", "--episodes", "1", "--seed",
                    "1", "--log-level", "info"},
                   run.env(), run.dir + "/sim.log");
  std::uint64_t ticks = 0;
  std::optional<msg::Pose2D> first;
  double moved = 0;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (ticks < 40 && sim.running() && std::chrono::steady_clock::now() < deadline) {
    r1.answer(1.5f);
    truth->take([&](const msg::SimTruth& t) {
      if (t.episode() == msg::WARM_UP_EPISODE) return;
      for (const auto& r : t.robots()) {
        if (r.robot_id() != "r1") continue;
        if (!first) first = r.pose();
        moved = std::max(moved, std::hypot(r.pose().x() - first->x(), r.pose().y() - first->y()));
      }
      ++ticks;
    });
    std::this_thread::sleep_for(1ms);
  }
  sim.signal(SIGINT);
  EXPECT_TRUE(sim.wait_for(10s));
  const std::string log = read_file(run.dir + "/sim.log");
  EXPECT_GE(ticks, 40u) << "the lockstep run stopped at an out-of-range answer\n" << log;
  EXPECT_LT(moved, 0.001) << "r1 moved on out-of-range commands";
  EXPECT_NE(log.find("out of range"), std::string::npos) << log;
}

TEST(Launch, LocalhostProfileSendsNothingOnOtherInterfaces) {
  LaunchRun run;
  const auto before = non_loopback_tx_packets();
  auto launch = run.launch("smoke3.yaml");
  const auto code = launch->wait_for(120s);
  const auto after = non_loopback_tx_packets();
  ASSERT_TRUE(code) << run.log();
  ASSERT_EQ(*code, 0) << run.log();
  for (const auto& [iface, n] : before) {
    EXPECT_EQ(after.at(iface), n) << iface << " sent " << after.at(iface) - n << " packets";
  }
}

TEST(Launch, SameSeedSameRun) {
  LaunchRun run;
  std::string reports[2];
  for (int i = 0; i < 2; ++i) {
    const std::string report = run.dir + "/report" + std::to_string(i) + ".json";
    auto launch = run.launch("smoke3.yaml", {"--seed", "7", "--report", report});
    const auto code = launch->wait_for(120s);
    ASSERT_TRUE(code) << run.log();
    ASSERT_EQ(*code, 0) << run.log();
    std::string json = read_file(report);
    // Wall time and speed differ between runs; everything else must not.
    json = json.substr(json.find("\"results\""));
    reports[i] = json;
  }
  EXPECT_EQ(reports[0], reports[1]);
}

TEST(Launch, CtrlCStopsEveryProcessCleanly) {
  LaunchRun run;
  auto launch = run.launch("test2_realtime.yaml");
  std::this_thread::sleep_for(3s);
  ASSERT_TRUE(launch->running()) << run.log();
  launch->signal(SIGINT);
  const auto code = launch->wait_for(5s);
  ASSERT_TRUE(code) << "launch did not stop within 5 s of SIGINT\n" << run.log();
  EXPECT_EQ(*code, 130) << run.log();
  EXPECT_EQ(processes_left_with_env(run.domain_entry()), "") << "a process outlived the launch";
}

TEST(Launch, BadScenarioIsOneClearLineAndExitTwo) {
  LaunchRun run;
  const std::string bad = run.dir + "/bad.yaml";
  std::ofstream(bad) << "name: bad\nclock: sometimes\nrobots: []\n";
  ChildProcess p({deploy_dir() + "/tacit", "launch", bad}, run.env(), run.dir + "/bad.log");
  const auto code = p.wait_for(30s);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 2);
  const std::string out = read_file(run.dir + "/bad.log");
  EXPECT_NE(out.find("bad.yaml"), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}

// A misspelt flag is the sim's one line and exit 2 before any agent starts (it was CLI11's two
// lines, exit 109, after three agents had started and were stopped again).
TEST(Launch, AMisspeltFlagIsOneLineAndExitTwoBeforeAnythingStarts) {
  LaunchRun run;
  auto launch = run.launch("smoke3.yaml", {"--log-levl", "warn"});
  const auto code = launch->wait_for(30s);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 2) << run.log();
  const std::string out = run.log();
  EXPECT_EQ(out.rfind("tacit-sim: ", 0), 0u) << out;
  EXPECT_NE(out.find("--log-levl"), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_EQ(out.find("agent r1"), std::string::npos) << "an agent started\n" << out;
}

// The sim's summary line names the localisation errors only when they were measured
// (--score-localisation): "pose_error_cm=-1.0" read as a figure.
TEST(Launch, TheSummaryLineHasNoLocalisationErrorsThatWereNotMeasured) {
  LaunchRun run;
  auto launch = run.launch("smoke3.yaml", {"--log-level", "warn"});
  const auto code = launch->wait_for(120s);
  ASSERT_TRUE(code) << run.log();
  ASSERT_EQ(*code, 0) << run.log();
  const std::string out = run.log();
  const auto line = out.find("episodes=1 goals=");
  ASSERT_NE(line, std::string::npos) << out;
  EXPECT_EQ(out.find("pose_error_cm", line), std::string::npos) << out;
  EXPECT_EQ(out.find("heading_error_deg", line), std::string::npos) << out;
}

// Runs one behaviour-alone scenario through the launcher and returns its report's episode
// and goal counts (a goal: the scenario's objective reached).
struct Counts {
  int episodes = 0, goals = 0;
};
Counts run_behaviour_alone(const std::string& scenario) {
  LaunchRun run;
  const std::string report = run.dir + "/report.json";
  auto launch = run.launch(scenario, {"--report", report});
  const auto code = launch->wait_for(240s);
  EXPECT_TRUE(code) << run.log();
  if (!code) return {};
  EXPECT_EQ(*code, 0) << run.log();
  const std::string json = read_file(report);
  return {std::stoi(json.substr(json.find("\"episodes\": ") + 12)),
          std::stoi(json.substr(json.find("\"goals\": ") + 9))};
}

// Issue 3: the shipped get object case-base, driving a robot alone from 50 seeded starts
// anywhere on the field facing anywhere, reaches the ball in at least 95 % of them.
TEST(LearntBehaviors, GetObjectReachesTheBallFromSeededStarts) {
  const Counts c = run_behaviour_alone("eval_get_object.yaml");
  EXPECT_EQ(c.episodes, 50);
  EXPECT_GE(c.goals, 48) << "reached the ball in " << c.goals << " of " << c.episodes << " starts";
}

// Issue 3: the shipped go sideline case-base, alone from 50 seeded starts, reaches the side
// line corridor near the enemy goal (|y| in [0.40, 0.75] m, x >= 0.6 m).
TEST(LearntBehaviors, GoSidelineReachesTheCorridorTowardsTheGoal) {
  const Counts c = run_behaviour_alone("eval_go_sideline.yaml");
  EXPECT_GE(c.goals, 45) << "reached the corridor in " << c.goals << " of 50 starts";
}

// Issue 3: the shipped avoid object case-base, alone from 50 seeded starts (the scenario's
// seed, not eval's), passes the stopped robot in its way by 0.35 m without touching it (a
// contact fails the episode) in at least 95 % of them.
TEST(LearntBehaviors, AvoidObjectPassesTheRobotInItsWayWithoutContact) {
  const Counts c = run_behaviour_alone("eval_avoid_object.yaml");
  EXPECT_EQ(c.episodes, 50);
  EXPECT_GE(c.goals, 48) << "passed without contact in " << c.goals << " of " << c.episodes;
}

// deploy/tacit eval: episodes reset over sim/control, reports agree, the last line is the
// machine-readable summary.
TEST(Eval, ReportsSeededEpisodesWithoutRestartingProcesses) {
  LaunchRun run;
  const std::string out = run.dir + "/eval";
  ChildProcess eval({deploy_dir() + "/tacit", "eval", deploy_dir() + "/scenarios/smoke3.yaml",
                     "--episodes", "3", "--seed", "5", "--out", out},
                    run.env(), run.dir + "/eval.log");
  const auto code = eval.wait_for(180s);
  ASSERT_TRUE(code) << read_file(run.dir + "/eval.log");
  ASSERT_EQ(*code, 0) << read_file(run.dir + "/eval.log") << read_file(out + "/launch.log");
  const std::string log = read_file(run.dir + "/eval.log");
  const std::string last = log.substr(log.rfind("success_rate="));
  EXPECT_NE(last.find("episodes=3"), std::string::npos) << last;
  const std::string csv = read_file(out + "/episodes.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;  // header + 3 episodes
  EXPECT_NE(read_file(out + "/report.json").find("\"episodes\": 3"), std::string::npos);
  EXPECT_EQ(processes_left_with_env(run.domain_entry()), "") << "a process outlived the eval";
}

// An agent refusing its configuration ends `deploy/tacit eval` at once: exit 2 and one line
// with the agent's reason (it was a minute's wait for the sim, then "the sim bridge never
// became ready (is it running with --controlled ...?)", exit 1, the reason in launch.log).
TEST(Eval, AnAgentRefusingItsConfigEndsTheEvalAtOnceWithItsReason) {
  LaunchRun run;
  std::string scenario = read_file(deploy_dir() + "/scenarios/smoke3.yaml");
  const std::string config = "agents/placeholder_defender.yaml";
  const std::string missing = run.dir + "/no_such_agent.yaml";
  scenario.replace(scenario.find(config), config.size(), missing);
  const std::string path = run.dir + "/bad_agent.yaml";
  std::ofstream(path) << scenario;
  const auto start = std::chrono::steady_clock::now();
  ChildProcess eval(
      {deploy_dir() + "/tacit", "eval", path, "--episodes", "2", "--out", run.dir + "/eval"},
      run.env(), run.dir + "/eval.log");
  const auto code = eval.wait_for(50s);
  ASSERT_TRUE(code) << "eval still waiting after 50 s\n" << read_file(run.dir + "/eval.log");
  EXPECT_EQ(*code, 2) << read_file(run.dir + "/eval.log");
  EXPECT_LT(std::chrono::steady_clock::now() - start, 30s);
  const std::string out = read_file(run.dir + "/eval.log");
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_EQ(out.rfind("tacit: eval: the run failed: tacit-agent: ", 0), 0u) << out;
  EXPECT_NE(out.find(missing + ": no such file"), std::string::npos) << out;
  EXPECT_EQ(processes_left_with_env(run.domain_entry()), "") << "a process outlived the eval";
}

// deploy/tacit with an unknown command: one line naming it and exit 2 (it printed the whole
// usage, 40 lines, on stderr).
TEST(Front, AnUnknownCommandIsOneLineAndExitTwo) {
  LaunchRun run;
  ChildProcess p({deploy_dir() + "/tacit", "evall"}, run.env(), run.dir + "/front.log");
  const auto code = p.wait_for(30s);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 2);
  const std::string out = read_file(run.dir + "/front.log");
  EXPECT_EQ(out.rfind("tacit: unknown command 'evall'", 0), 0u) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}

// deploy/tacit eval checks its own flags: one line and exit 2 (a flag with no value was bash's
// "line 398: 2: --episodes needs a value", exit 1; a bad count came from tacit-eval, then
// "the run failed", exit 1).
TEST(Front, EvalFlagsWithoutAValueOrNotANumberAreOneLineAndExitTwo) {
  LaunchRun run;
  const std::string scenario = deploy_dir() + "/scenarios/smoke3.yaml";
  int k = 0;
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {"--episodes"}, {"--episodes", "abc"}, {"--episodes", "0"}, {"--seed", "-3"}}) {
    std::vector<std::string> argv = {deploy_dir() + "/tacit", "eval", scenario};
    argv.insert(argv.end(), bad.begin(), bad.end());
    argv.insert(argv.end(), {"--out", run.dir + "/eval"});
    if (bad.size() == 1) argv.resize(4);  // the flag last, with nothing after it
    const std::string log = run.dir + "/front" + std::to_string(k++) + ".log";
    ChildProcess p(argv, run.env(), log);
    const auto code = p.wait_for(30s);
    ASSERT_TRUE(code);
    const std::string out = read_file(log);
    EXPECT_EQ(*code, 2) << bad[0] << "\n" << out;
    EXPECT_EQ(out.rfind("tacit: eval: " + bad[0], 0), 0u) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  }
}

// Every process shell: a misspelt flag, or a --log-level spdlog does not know (it silently
// turned logging off), is one line "<program>: ... (see --help)" and exit 2.
TEST(Shells, AMisspeltFlagOrAnUnknownLogLevelIsOneLineAndExitTwo) {
  LaunchRun run;
  const std::string scenario = deploy_dir() + "/scenarios/smoke3.yaml";
  const std::string config = deploy_dir() + "/agents/placeholder_attacker.yaml";
  const std::vector<std::vector<std::string>> shells = {
      {"tacit-sim", "--scenario", scenario},
      {"tacit-eval", "--scenario", scenario},
      {"tacit-agent", "--robot", "r1", "--team", "blue", "--config", config},
      {"tacit-teleop", "--robot", "r1", "--behavior", "get_object"},
      {"tacit-viewer", "--headless"},
  };
  int k = 0;
  for (const auto& shell : shells) {
    for (const std::vector<std::string>& bad :
         {std::vector<std::string>{"--log-levl", "warn"}, {"--log-level", "verbose"}}) {
      std::vector<std::string> argv = {build_dir() + "/bin/" + shell[0]};
      argv.insert(argv.end(), shell.begin() + 1, shell.end());
      argv.insert(argv.end(), bad.begin(), bad.end());
      const std::string log = run.dir + "/shell" + std::to_string(k++) + ".log";
      ChildProcess p(argv, run.env(), log);
      const auto code = p.wait_for(30s);
      ASSERT_TRUE(code) << shell[0] << " " << bad[0] << " did not exit";
      const std::string out = read_file(log);
      EXPECT_EQ(*code, 2) << shell[0] << " " << bad[0] << "\n" << out;
      EXPECT_EQ(out.rfind(shell[0] + ": ", 0), 0u) << out;
      EXPECT_NE(out.find(bad[1] == "warn" ? "--log-levl" : "verbose"), std::string::npos) << out;
      EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    }
  }
}

TEST(Agent, BadConfigAndFlagsExitTwo) {
  LaunchRun run;
  const std::string bin = build_dir() + "/bin/tacit-agent";
  const std::string bad = run.dir + "/agent.yaml";
  std::ofstream(bad) << "controller: placeholder_attacker\nlocalization: {num_particles: -5}\n";
  ChildProcess p({bin, "--robot", "r1", "--team", "blue", "--config", bad}, run.env(),
                 run.dir + "/agent.log");
  auto code = p.wait_for(30s);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 2) << read_file(run.dir + "/agent.log");
  EXPECT_NE(read_file(run.dir + "/agent.log").find("localization.num_particles"), std::string::npos)
      << read_file(run.dir + "/agent.log");
  ChildProcess q({bin, "--robot", "R1", "--team", "blue", "--config", bad}, run.env(),
                 run.dir + "/agent2.log");
  code = q.wait_for(30s);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 2);
}

}  // namespace
}  // namespace tacit::testing
