// DDS Security end to end, real processes on loopback: `deploy/tacit security init` makes
// the team's material; with `secure: true` a participant without an identity neither hears
// the team nor moves a robot, an authenticated teleop for r1 cannot drive r2 (neither
// through its own Fast DDS nor past the others' checks), and test 2 plays as before.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "domain.hpp"
#include "process.hpp"
#include "tacit/contract/dds.hpp"

namespace tacit::testing {
namespace {

namespace topics = tacit::contract::topics;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct SecureRun {
  int domain = claim_domain(57);
  std::string dir = fresh_test_dir("tacit_sec");
  std::string security = dir + "/security";  // the team's security directory
  std::map<std::string, std::string> env() const {
    return {{"TACIT_DOMAIN_ID", std::to_string(domain)},
            {"TACIT_BUILD_DIR", build_dir()},
            {"TACIT_SECURITY_DIR", security}};
  }
  // deploy/tacit security init for these robots; returns its exit code.
  int init(const std::string& robots) const {
    ChildProcess p({deploy_dir() + "/tacit", "security", "init", security, "--robots", robots},
                   env(), dir + "/init.log");
    return p.wait_for(60s).value_or(-1);
  }
  std::string init_log() const { return read_file(dir + "/init.log"); }
  // Two robots standing still (no controller moves them) far apart, real-time clock.
  std::string pair_scenario(bool secure) const {
    const std::string path = dir + (secure ? "/pair_secure.yaml" : "/pair.yaml");
    std::ofstream(path) << "name: pair\n"
                        << "secure: " << (secure ? "true" : "false") << "\n"
                        << R"(clock: realtime
episode_timeout_s: 120
seed: 3
command_timeout_s: 0.3
ball:
  start: {x: 0.6, y: -0.5}
robots:
  - id: r1
    team: blue
    config: agents/stopped.yaml
    start: {x: -0.6, y: 0.4, theta_deg: 0}
  - id: r2
    team: blue
    config: agents/stopped.yaml
    start: {x: -0.6, y: -0.4, theta_deg: 0}
)";
    return path;
  }
  std::unique_ptr<ChildProcess> launch(const std::string& scenario) const {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{deploy_dir() + "/tacit", "launch", scenario, "--log-level",
                                 "warn"},
        env(), dir + "/launch.log");
  }
  std::string log() const { return read_file(dir + "/launch.log"); }
  contract::ParticipantOptions as(const std::string& name, const std::string& identity,
                                  const std::string& security_dir) const {
    return {.name = name, .domain_id = domain, .security_dir = security_dir, .identity = identity};
  }
};

// Where each robot is, from sim/truth.
struct Positions {
  std::map<std::string, std::pair<double, double>> now;
  void take(contract::Reader<msg::SimTruth>& truth) {
    truth.take([&](const msg::SimTruth& t) {
      for (const auto& r : t.robots()) now[r.robot_id().to_string()] = {r.pose().x(), r.pose().y()};
    });
  }
  bool has(const std::string& id) const { return now.count(id) > 0; }
};

double moved(const Positions& a, const Positions& b, const std::string& id) {
  const auto [x0, y0] = a.now.at(id);
  const auto [x1, y1] = b.now.at(id);
  return std::hypot(x1 - x0, y1 - y0);
}

// Waits until `truth` has shown both robots (the sim and its reader talk).
bool wait_for_field(contract::Reader<msg::SimTruth>& truth, Positions& p,
                    std::chrono::seconds limit) {
  const auto deadline = Clock::now() + limit;
  while (Clock::now() < deadline && !(p.has("r1") && p.has("r2"))) {
    p.take(truth);
    std::this_thread::sleep_for(20ms);
  }
  return p.has("r1") && p.has("r2");
}

msg::TeleopCommand drive_forward(const std::string& robot, std::uint32_t seq) {
  msg::TeleopCommand t;
  t.robot_id(robot);
  t.sequence_number(seq);
  t.training(true);
  t.behavior("get_object");
  t.stamp(static_cast<double>(seq) * 0.01);
  t.forward(1.0f);
  return t;
}

struct StrangerResult {
  double r1_moved_m = 0;
  int poses_heard = 0;
  int truths_heard = 0;
  int commands_sent = 0;
};

// A participant with no identity drives r1 forward for 3 s (motion commands straight to
// the robot, and training-mode teleop commands to its agent) and listens to the team.
// `observer` (authenticated when the run is secure) watches where r1 is.
StrangerResult stranger_against(const SecureRun& run, bool secure) {
  const std::string scenario = run.pair_scenario(secure);
  auto launch = run.launch(scenario);
  StrangerResult out;
  contract::Participant observer(
      run.as("test_observer", "viewer", secure ? run.security : std::string()));
  auto truth = observer.reader(topics::kSimTruth);
  Positions before;
  EXPECT_TRUE(wait_for_field(*truth, before, 60s)) << run.log();
  if (!before.has("r1")) return out;

  contract::Participant stranger({.name = "test_stranger", .domain_id = run.domain});
  EXPECT_FALSE(stranger.secure());
  auto cmd = stranger.writer(topics::kCommand, "r1");
  auto teleop = stranger.writer(topics::kTeleop, "r1");
  auto poses = stranger.reader(topics::kTeamPose);
  auto stranger_truth = stranger.reader(topics::kSimTruth);
  msg::MotionCommand forward;
  forward.robot_id("r1");
  forward.forward(1.0f);
  const auto until = Clock::now() + 3s;
  std::uint32_t seq = 0;
  while (Clock::now() < until) {
    cmd.write(forward);
    teleop.write(drive_forward("r1", ++seq));
    ++out.commands_sent;
    out.poses_heard += poses->take([](const msg::PoseEstimate&) {});
    out.truths_heard += stranger_truth->take([](const msg::SimTruth&) {});
    truth->take([](const msg::SimTruth&) {});
    std::this_thread::sleep_for(10ms);
  }
  // The robot stops on its own once commands go stale; let the last ones land first.
  std::this_thread::sleep_for(500ms);
  Positions after;
  after.take(*truth);
  std::this_thread::sleep_for(200ms);
  after.take(*truth);
  EXPECT_TRUE(after.has("r1")) << "no truth from the sim after the drive\n" << run.log();
  if (after.has("r1")) out.r1_moved_m = moved(before, after, "r1");
  launch->signal(SIGINT);
  const auto code = launch->wait_for(10s);
  EXPECT_TRUE(code) << "launch did not stop\n" << run.log();
  return out;
}

TEST(Security, ParticipantWithoutIdentityNeitherHearsPosesNorMovesARobot) {
  SecureRun run;
  ASSERT_EQ(run.init("r1,r2"), 0) << run.init_log();
  // The same stranger on an open team: it hears the poses and drives r1 (the test can fail).
  const StrangerResult open = stranger_against(run, false);
  EXPECT_GT(open.poses_heard, 0) << run.log();
  EXPECT_GT(open.r1_moved_m, 0.2) << run.log();
  const StrangerResult closed = stranger_against(run, true);
  EXPECT_GT(closed.commands_sent, 100);
  EXPECT_EQ(closed.poses_heard, 0);
  EXPECT_EQ(closed.truths_heard, 0);
  EXPECT_LT(closed.r1_moved_m, 0.005) << "commands of a stranger were acted on\n" << run.log();
  RecordProperty("open_r1_moved_mm", static_cast<int>(open.r1_moved_m * 1000));
  RecordProperty("open_poses_heard", open.poses_heard);
  RecordProperty("stranger_commands_sent", closed.commands_sent);
  RecordProperty("stranger_r1_moved_mm", static_cast<int>(closed.r1_moved_m * 1000));
}

// A copy of the team's material for identity `name` whose governance (signed by the team's
// CA) turns write access control off, as a participant that wants to skip its own checks.
std::string lax_copy(const SecureRun& run, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path lax = run.dir + "/lax";
  fs::create_directories(lax / "identities");
  fs::copy_file(run.security + "/ca.pem", lax / "ca.pem");
  fs::copy(run.security + "/identities/" + name, lax / "identities" / name,
           fs::copy_options::recursive);
  std::string xml = read_file(run.security + "/governance.xml");
  const std::string on = "<enable_write_access_control>true</enable_write_access_control>";
  const auto at = xml.find(on);
  EXPECT_NE(at, std::string::npos);
  if (at == std::string::npos) return lax.string();
  xml.replace(at, on.size(), "<enable_write_access_control>false</enable_write_access_control>");
  std::ofstream((lax / "governance.xml").string()) << xml;
  ChildProcess sign({"openssl", "smime", "-sign", "-text", "-in", (lax / "governance.xml").string(),
                     "-out", (lax / "governance.p7s").string(), "-signer", run.security + "/ca.pem",
                     "-inkey", run.security + "/ca.key"},
                    {}, run.dir + "/sign.log");
  EXPECT_EQ(sign.wait_for(30s).value_or(-1), 0) << read_file(run.dir + "/sign.log");
  return lax.string();
}

// Drives r1 and r2 forward for `duration` over whichever writers exist; returns the most
// readers the r2 writer ever matched.
int drive(contract::Writer<msg::TeleopCommand>* to_r1, contract::Writer<msg::TeleopCommand>* to_r2,
          contract::Reader<msg::SimTruth>& truth, std::chrono::milliseconds duration) {
  const auto until = Clock::now() + duration;
  std::uint32_t seq = 0;
  int r2_matched = 0;
  while (Clock::now() < until) {
    ++seq;
    if (to_r1) to_r1->write(drive_forward("r1", seq));
    if (to_r2) {
      to_r2->write(drive_forward("r2", seq));
      r2_matched = std::max(r2_matched, to_r2->matched());
    }
    truth.take([](const msg::SimTruth&) {});
    std::this_thread::sleep_for(20ms);
  }
  std::this_thread::sleep_for(800ms);  // training mode ends 500 ms after the last command
  return r2_matched;
}

Positions settle(contract::Reader<msg::SimTruth>& truth) {
  Positions p;
  p.take(truth);
  std::this_thread::sleep_for(200ms);
  p.take(truth);
  return p;
}

TEST(Security, AuthenticatedTeleopForR1CannotMoveR2) {
  SecureRun run;
  ASSERT_EQ(run.init("r1,r2"), 0) << run.init_log();
  auto launch = run.launch(run.pair_scenario(true));
  contract::Participant observer(run.as("test_observer", "viewer", run.security));
  auto truth = observer.reader(topics::kSimTruth);
  Positions before;
  ASSERT_TRUE(wait_for_field(*truth, before, 60s)) << run.log();

  // teleop_r1 drives r1; for r2 (its teleop topic, or its motion commands straight to the
  // robot) Fast DDS refuses it a writer: its permissions name robot/r1/teleop only.
  {
    contract::Participant teleop(run.as("test_teleop", "teleop_r1", run.security));
    EXPECT_TRUE(teleop.secure());
    auto to_r1 = teleop.writer(topics::kTeleop, "r1");
    EXPECT_THROW(teleop.writer(topics::kTeleop, "r2"), contract::DdsError);
    EXPECT_THROW(teleop.writer(topics::kCommand, "r2"), contract::DdsError);
    EXPECT_THROW(teleop.writer(topics::kTeamPose, "r2"), contract::DdsError);
    drive(&to_r1, nullptr, *truth, 3s);
  }
  const Positions driven = settle(*truth);
  ASSERT_TRUE(driven.has("r1") && driven.has("r2")) << run.log();
  EXPECT_GT(moved(before, driven, "r1"), 0.2) << "teleop_r1 never drove r1\n" << run.log();
  EXPECT_LT(moved(before, driven, "r2"), 0.005) << "r2 moved\n" << run.log();

  // The same identity with a governance that skips its own write checks gets its writers,
  // but no one matches them (Fast DDS requires the same protection on both sides): neither
  // robot moves.
  contract::Participant rogue(run.as("test_rogue", "teleop_r1", lax_copy(run, "teleop_r1")));
  auto rogue_r1 = rogue.writer(topics::kTeleop, "r1");
  auto rogue_r2 = rogue.writer(topics::kTeleop, "r2");
  const int r2_matched = drive(&rogue_r1, &rogue_r2, *truth, 3s);
  const Positions after = settle(*truth);
  EXPECT_EQ(r2_matched, 0) << "r2's agent matched teleop_r1's writer on robot/r2/teleop";
  EXPECT_EQ(rogue_r1.matched(), 0);
  EXPECT_LT(moved(driven, after, "r2"), 0.005) << "r2 obeyed teleop_r1\n" << run.log();
  EXPECT_LT(moved(driven, after, "r1"), 0.005) << "a tampered teleop drove r1\n" << run.log();
  launch->signal(SIGINT);
  EXPECT_TRUE(launch->wait_for(10s)) << run.log();
}

// Test 2 in the lockstep sim over `deploy/tacit eval` (detections sensing, to stay short):
// the same seeded episodes, with and without security (the shipped scenario, and the same
// file with `secure: true`), play out the same: security changes who may talk, not what is
// said.
TEST(Security, Test2PlaysTheSameEpisodesWithSecurityOn) {
  SecureRun run;
  ASSERT_EQ(run.init("r1,r2,r3"), 0) << run.init_log();
  const std::string shipped = deploy_dir() + "/scenarios/test2_detections.yaml";
  const std::string secured = run.dir + "/test2_detections_secure.yaml";
  std::ofstream(secured) << "secure: true\n" << read_file(shipped);
  std::string rows[2];
  for (int secure = 0; secure < 2; ++secure) {
    const std::string out = run.dir + (secure ? "/eval_secure" : "/eval_open");
    const std::string scenario =
        deploy_dir() + (secure ? "/scenarios/test2_secure.yaml" : "/scenarios/test2.yaml");
    ChildProcess eval(
        {deploy_dir() + "/tacit", "eval", scenario, "--episodes", "3", "--seed", "4", "--out", out},
        run.env(), out + ".log");
    const auto code = eval.wait_for(240s);
    ASSERT_TRUE(code) << read_file(out + ".log");
    ASSERT_EQ(*code, 0) << read_file(out + ".log") << read_file(out + "/launch.log");
    const std::string log = read_file(out + ".log");
    ASSERT_NE(log.find("episodes=3"), std::string::npos) << log;
    if (secure) {
      EXPECT_NE(read_file(out + "/launch.log").find("DDS Security on"), std::string::npos)
          << read_file(out + "/launch.log");
    }
    // episode, seed, outcome, time: everything but the wall clock.
    std::istringstream csv(read_file(out + "/episodes.csv"));
    std::string line;
    while (std::getline(csv, line)) {
      std::vector<std::string> cells;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
      for (std::size_t i = 0; i < std::min<std::size_t>(cells.size(), 4); ++i) {
        rows[secure] += cells[i] + ",";
      }
      rows[secure] += "\n";
    }
  }
  EXPECT_EQ(rows[0], rows[1]);
}

TEST(Security, MissingIdentityIsOneClearError) {
  SecureRun run;
  ASSERT_EQ(run.init("r1"), 0) << run.init_log();
  EXPECT_THROW(contract::Participant(run.as("tacit_agent_r7", "", run.security)),
               contract::DdsError);
  try {
    contract::Participant p(run.as("tacit_agent_r7", "", run.security));
  } catch (const contract::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("identities/agent_r7"), std::string::npos) << e.what();
  }
  // The identity of a robot that is there works.
  contract::Participant ok(run.as("tacit_agent_r1", "", run.security));
  EXPECT_TRUE(ok.secure());
  EXPECT_EQ(ok.identity(), "agent_r1");
}

}  // namespace
}  // namespace tacit::testing
