// A hostile participant on the team's domain (issue 6, part 5): it publishes NaN, infinite,
// out-of-range and malformed samples on every topic the agents and the sim bridge read, and
// well-formed samples addressed to the wrong robot (a command on r1's topic whose robot_id
// says r2, sensing on r1's topic for r2, poses from robots that are not on the team). None of
// it may move a robot, stall an agent or enter a world model. Every robot runs the stopped
// controller in real time, so any motion seen in the truth comes from the hostile samples;
// the last phase sends r1 a well-formed teleop command of its own and checks that it moves:
// the hostile participant is heard, so the quiet phase means something.
//
// Out of scope here, because without DDS Security a well-formed sample from a stranger is
// indistinguishable from the real one (that is part 4, access control): a plausible command
// or teleop for the robot the topic names, a plausible sensing sample, a 'finished' game.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "launch_run.hpp"
#include "tacit/contract/dds.hpp"
#include "tacit/geometry.hpp"

namespace tacit::testing {
namespace {

namespace topics = tacit::contract::topics;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Three robots that never move by themselves; real time, so the latest command is obeyed.
constexpr const char* kScenario = R"(name: hostile
clock: realtime
control_period_s: 0.1
episodes: 1
episode_timeout_s: 300
seed: 3
ball:
  start: {x: 0.0, y: -0.5}
robots:
  - {id: r1, team: blue, config: agents/stopped.yaml, start: {x: -0.6, y: 0.4, theta_deg: 0}}
  - {id: r2, team: blue, config: agents/stopped.yaml, start: {x: -0.6, y: -0.3, theta_deg: 0}}
  - {id: r3, team: yellow, config: agents/stopped.yaml, start: {x: 0.6, y: 0.2, theta_deg: 180}}
)";

struct Seen {
  std::map<std::string, Pose2> truth;
  std::map<std::string, std::uint64_t> tick;
  std::map<std::string, int> teammates;
  std::map<std::string, int> max_teammates;
  std::map<std::string, std::uint32_t> rejected;
};

class Hostile {
 public:
  explicit Hostile(int domain)
      : p_({.name = "test_hostile", .domain_id = domain}),
        truth_(p_.reader(topics::kSimTruth)),
        status_(p_.reader(topics::kAgentStatus)),
        pose_(p_.writer(topics::kTeamPose)),
        cmd_r1_(p_.writer(topics::kCommand, "r1")),
        cmd_r2_(p_.writer(topics::kCommand, "r2")),
        teleop_r1_(p_.writer(topics::kTeleop, "r1")),
        teleop_r2_(p_.writer(topics::kTeleop, "r2")),
        sensing_r1_(p_.writer(topics::kSensing, "r1")),
        game_(p_.writer(topics::kGameState)),
        control_(p_.writer(topics::kSimControl)),
        status_out_(p_.writer(topics::kAgentStatus)) {}

  void observe(Seen& seen) {
    truth_->take([&](const msg::SimTruth& t) {
      for (const auto& r : t.robots()) {
        seen.truth[r.robot_id().to_string()] = {r.pose().x(), r.pose().y(), r.pose().theta()};
      }
    });
    status_->take([&](const msg::AgentStatus& s) {
      seen.tick[s.robot_id()] = std::max(seen.tick[s.robot_id()], s.tick());
      seen.teammates[s.robot_id()] = s.teammates_known();
      seen.max_teammates[s.robot_id()] =
          std::max<int>(seen.max_teammates[s.robot_id()], s.teammates_known());
      seen.rejected[s.robot_id()] = std::max(seen.rejected[s.robot_id()], s.rejected_samples());
    });
  }

  // One round of everything hostile.
  void attack(std::uint64_t round) {
    // team/pose: not finite, out of range, malformed; then well-formed poses from blue
    // robots the referee never named (r9, and ids made up on the fly).
    for (int k = 0; k < 7; ++k) {
      msg::PoseEstimate p = plausible_pose("r2");
      switch (k) {
        case 0:
          p.pose().x(kNaN);
          break;
        case 1:
          p.pose().y(1e9);
          break;
        case 2:
          p.pose().theta(kInf);
          break;
        case 3:
          p.covariance()[4] = kNaN;
          break;
        case 4:
          p.team(7);
          break;
        case 5:
          p.robot_id("R2 ");
          break;
        case 6:
          p.ball_seen(true);
          p.ball_x(kNaN);
          break;
      }
      pose_.write(p);
    }
    pose_.write(plausible_pose("r9"));
    pose_.write(plausible_pose("x" + std::to_string(round % 500)));

    // Commands: wrong robot (well-formed, forward 1) on both robots' topics, and bad values.
    msg::MotionCommand c;
    c.robot_id("r2");
    c.forward(1.0f);
    c.turn(1.0f);
    cmd_r1_.write(c);
    c.robot_id("r1");
    cmd_r2_.write(c);
    for (float bad : {std::numeric_limits<float>::quiet_NaN(),
                      std::numeric_limits<float>::infinity(), 2.0f, -1e30f}) {
      msg::MotionCommand b;
      b.robot_id("r1");
      b.forward(bad);
      cmd_r1_.write(b);
      b.forward(0.5f);
      b.strafe(bad);
      cmd_r1_.write(b);
    }
    msg::MotionCommand bad_action;
    bad_action.robot_id("r1");
    bad_action.action(9);
    cmd_r1_.write(bad_action);

    // Teleop in training mode: out-of-range axes for r1, a well-formed one for r2 on r1's
    // topic, and one for r1 on r2's topic.
    msg::TeleopCommand t;
    t.robot_id("r1");
    t.training(true);
    t.behavior("get_object");
    t.sequence_number(static_cast<std::uint32_t>(round));
    t.forward(5.0f);
    teleop_r1_.write(t);
    t.forward(std::numeric_limits<float>::quiet_NaN());
    teleop_r1_.write(t);
    t.forward(1.0f);
    t.action(3);
    teleop_r1_.write(t);
    t.action(0);
    t.robot_id("r2");
    teleop_r1_.write(t);
    t.robot_id("r1");
    teleop_r2_.write(t);

    // Sensing on r1's topic: absurd values, and a well-formed sample for r2 from an episode
    // and a tick far ahead (it would restart r1's filter and stall its answers if believed).
    msg::RobotSensing s;
    s.robot_id("r2");
    s.tick(std::numeric_limits<std::uint64_t>::max() - 5);
    s.episode(77);
    s.stamp(1.0);
    sensing_r1_.write(s);
    s.robot_id("r1");
    s.stamp(kNaN);
    sensing_r1_.write(s);
    s.stamp(1.0);
    s.odom().dx(1e9);
    sensing_r1_.write(s);
    s.odom().dx(0);
    msg::LandmarkDetection far;
    far.landmark_id(9999);
    far.range(1e9f);
    s.landmarks().push_back(far);
    sensing_r1_.write(s);
    s.landmarks().clear();
    msg::ObjectDetection odd;
    odd.kind(9);
    odd.bearing(std::numeric_limits<float>::infinity());
    s.objects().push_back(odd);
    sensing_r1_.write(s);

    // Referee and tools: a phase that does not exist, a control command that does not.
    msg::GameState g;
    g.phase(200);
    g.episode_time(kNaN);
    game_.write(g);
    msg::SimControl ctl;
    ctl.command(99);
    control_.write(ctl);
    msg::AgentStatus st;
    st.robot_id("r1");
    st.forward(kNaN);
    st.teammates_known(1);
    status_out_.write(st);
  }

  void drive_r1(std::uint32_t seq) {
    msg::TeleopCommand t;
    t.robot_id("r1");
    t.training(true);
    t.behavior("get_object");
    t.sequence_number(seq);
    t.forward(1.0f);
    teleop_r1_.write(t);
  }

 private:
  static msg::PoseEstimate plausible_pose(const std::string& id) {
    msg::PoseEstimate p;
    p.robot_id(id);
    p.team(msg::TEAM_BLUE);
    p.tick(1);
    p.stamp(0.1);
    p.pose().x(0.0);
    p.pose().y(0.1);
    p.covariance()[0] = p.covariance()[4] = 0.01;
    p.has_ball(true);
    return p;
  }

  contract::Participant p_;
  std::unique_ptr<contract::Reader<msg::SimTruth>> truth_;
  std::unique_ptr<contract::Reader<msg::AgentStatus>> status_;
  contract::Writer<msg::PoseEstimate> pose_;
  contract::Writer<msg::MotionCommand> cmd_r1_, cmd_r2_;
  contract::Writer<msg::TeleopCommand> teleop_r1_, teleop_r2_;
  contract::Writer<msg::RobotSensing> sensing_r1_;
  contract::Writer<msg::GameState> game_;
  contract::Writer<msg::SimControl> control_;
  contract::Writer<msg::AgentStatus> status_out_;
};

double moved(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(Hostile, ExtremeNaNOutOfRangeAndWrongRobotSamplesChangeNothing) {
  LaunchRun run;
  const int domain = run.domain;
  const std::string scenario = run.dir + "/hostile.yaml", report = run.dir + "/report.json",
                    log = run.dir + "/launch.log";
  std::ofstream(scenario) << kScenario;
  Hostile hostile(domain);
  ChildProcess launch({deploy_dir() + "/tacit", "launch", scenario, "--report", report}, run.env(),
                      log);

  // Up: truth for every robot, every agent answering, r1 and r2 knowing each other.
  Seen seen;
  const auto up_by = Clock::now() + 60s;
  while (Clock::now() < up_by && launch.running() &&
         !(seen.truth.size() == 3 && seen.tick.size() == 3 && seen.teammates["r1"] == 1 &&
           seen.teammates["r2"] == 1)) {
    hostile.observe(seen);
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(seen.truth.size(), 3u) << read_file(log);
  ASSERT_EQ(seen.tick.size(), 3u) << read_file(log);

  // Phase 1: three seconds of hostile samples.
  const Seen before = seen;
  seen.max_teammates.clear();
  std::uint64_t round = 0;
  for (const auto end = Clock::now() + 3s; Clock::now() < end && launch.running(); ++round) {
    hostile.attack(round);
    hostile.observe(seen);
    std::this_thread::sleep_for(5ms);
  }
  // Anything acted on would show within a control period or two.
  for (const auto end = Clock::now() + 400ms; Clock::now() < end;) {
    hostile.observe(seen);
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_TRUE(launch.running()) << read_file(log);
  const Seen after_attack = seen;
  for (const char* id : {"r1", "r2", "r3"}) {
    EXPECT_LT(moved(before.truth.at(id), after_attack.truth.at(id)), 0.01)
        << id << " moved under hostile samples";
    EXPECT_GE(after_attack.tick.at(id), before.tick.at(id) + 20)
        << "agent " << id << " stopped answering under hostile samples";
  }
  EXPECT_EQ(after_attack.max_teammates.at("r1"), 1) << "a robot not on the team entered r1's world";
  EXPECT_EQ(after_attack.max_teammates.at("r2"), 1) << "a robot not on the team entered r2's world";
  EXPECT_EQ(after_attack.max_teammates.at("r3"), 0);
  EXPECT_GT(after_attack.rejected.at("r1"), before.rejected.at("r1")) << "r1 counted no bad sample";
  EXPECT_GT(after_attack.rejected.at("r2"), before.rejected.at("r2")) << "r2 counted no bad sample";

  // Phase 2, the control: a well-formed teleop command for r1 on r1's topic is obeyed.
  for (const auto end = Clock::now() + 2s; Clock::now() < end && launch.running(); ++round) {
    hostile.drive_r1(static_cast<std::uint32_t>(1000000 + round));
    hostile.observe(seen);
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_GT(moved(after_attack.truth.at("r1"), seen.truth.at("r1")), 0.05)
      << "r1 ignored a well-formed teleop command: the hostile participant was never heard";
  EXPECT_LT(moved(after_attack.truth.at("r2"), seen.truth.at("r2")), 0.01);

  launch.signal(SIGINT);
  const auto code = launch.wait_for(10s);
  ASSERT_TRUE(code) << read_file(log);
  EXPECT_EQ(*code, 130) << read_file(log);
  const std::string json = read_file(report);
  const auto at = json.find("\"rejected_samples\": ");
  ASSERT_NE(at, std::string::npos) << json << read_file(log);
  EXPECT_GT(std::stoll(json.substr(at + 20)), 0) << "the sim counted no bad command";
  EXPECT_EQ(processes_left_with_env(run.domain_entry()), "") << "a process outlived the launch";
}

}  // namespace
}  // namespace tacit::testing
