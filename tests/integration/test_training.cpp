// Training end to end, as separate processes: the scripted demonstrator or a joystick (a
// FIFO of struct js_event records) drives a robot in training mode; the recorder's log
// stays readable when the recorder is killed with SIGKILL mid-run; a person's trainer
// (joystick, keyboard on a pseudo-terminal) says whether the robot listens.

#include <gtest/gtest.h>
#include <linux/joystick.h>
#include <pty.h>
#include <sys/stat.h>
#include <termios.h>

#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "domain.hpp"
#include "process.hpp"
#include "stand_in_agent.hpp"
#include "tacit/contract/dds.hpp"
#include "tacit/training/training_log.hpp"

namespace tacit::testing {
namespace {

using namespace std::chrono_literals;
namespace topics = tacit::contract::topics;

struct TrainingRun {
  int domain = claim_domain(101);
  std::string dir = fresh_test_dir("tacit_train");
  std::map<std::string, std::string> env() const {
    return {{"TACIT_DOMAIN_ID", std::to_string(domain)}, {"TACIT_BUILD_DIR", build_dir()}};
  }
  std::unique_ptr<ChildProcess> launch(const std::string& scenario) const {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{deploy_dir() + "/tacit", "launch",
                                 deploy_dir() + "/scenarios/" + scenario, "--log-level", "warn"},
        env(), dir + "/launch.log");
  }
  std::unique_ptr<ChildProcess> teleop(std::vector<std::string> args, int stdin_fd = -1) const {
    std::vector<std::string> argv = {build_dir() + "/bin/tacit-teleop", "--robot", "r1"};
    argv.insert(argv.end(), args.begin(), args.end());
    return std::make_unique<ChildProcess>(argv, env(), teleop_log(), stdin_fd);
  }
  std::string teleop_log() const { return dir + "/teleop.log"; }
  // Whether the teleop's log says `text` within `timeout` (false at once if it exits first).
  bool teleop_says(ChildProcess& teleop, const std::string& text,
                   std::chrono::milliseconds timeout) const {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      const bool alive = teleop.running();
      if (read_file(teleop_log()).find(text) != std::string::npos) return true;
      if (!alive) return false;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }
};

TEST(Training, RecorderKilledMidRunLeavesAReadableLog) {
  TrainingRun run;
  const std::string log = run.dir + "/get_object.csv";
  auto sim = run.launch("train_get_object.yaml");
  auto teleop = run.teleop({"--behavior", "get_object", "--log", log, "--duration-s", "3000"});
  // Let it record for a while, then kill the recorder without warning.
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  std::uintmax_t size = 0;
  while (std::chrono::steady_clock::now() < deadline && teleop->running()) {
    if (std::filesystem::exists(log)) size = std::filesystem::file_size(log);
    if (size > 60000) break;
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_TRUE(teleop->running()) << read_file(run.dir + "/teleop.log");
  ASSERT_GT(size, 60000u) << "nothing recorded\n" << read_file(run.dir + "/launch.log");
  teleop->signal(SIGKILL);
  ASSERT_TRUE(teleop->wait_for(5s));
  sim->signal(SIGINT);
  EXPECT_TRUE(sim->wait_for(10s));

  const training::TrainingLog read = training::read_training_log(log);
  EXPECT_EQ(read.header.behavior, "get_object");
  EXPECT_LE(read.torn_lines, 1);
  EXPECT_TRUE(read.bad_lines.empty()) << read.bad_lines.front();
  ASSERT_GT(read.records.size(), 200u);
  // Every sample of the robot is a record, in order. Only where a run ends may one be missing:
  // the robot's answer to the tick the trainer asked for a reset on, which the sim never ran,
  // is not training and is not recorded (it exists or not depending on timing). That holds for
  // the very first run too: a start the trainer turns down ends its run on its first tick.
  const auto& first = read.records.front();
  ASSERT_TRUE(first.seq == 1u || (first.seq == 2u && first.episode > 0))
      << "the first record is #" << first.seq << " (episode " << first.episode << ")";
  for (std::size_t i = 1; i < read.records.size(); ++i) {
    const auto& a = read.records[i - 1];
    const auto& b = read.records[i];
    const std::uint64_t most = a.seq + (b.episode != a.episode ? 2 : 1);
    ASSERT_TRUE(b.seq == a.seq + 1 || b.seq == most)
        << "a record was lost before the kill: #" << a.seq << " (episode " << a.episode
        << ") then #" << b.seq << " (episode " << b.episode << ")";
  }
}

void write_event(int fd, std::uint8_t type, std::uint8_t number, std::int16_t value) {
  js_event e{};
  e.time = 0;
  e.type = type;
  e.number = number;
  e.value = value;
  ASSERT_EQ(write(fd, &e, sizeof e), static_cast<ssize_t>(sizeof e));
}

TEST(Training, AJoystickDrivesTheRobotInTrainingModeAndIsRecorded) {
  TrainingRun run;
  const std::string fifo = run.dir + "/js0";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  const std::string log = run.dir + "/go_sideline.csv";
  auto sim = run.launch("train_go_sideline.yaml");
  auto teleop = run.teleop(
      {"--behavior", "go_sideline", "--source", "joystick", "--device", fifo, "--log", log});
  const int fd = open(fifo.c_str(), O_WRONLY);  // waits for the teleop to open it
  ASSERT_GE(fd, 0) << std::strerror(errno);
  // Left stick fully up: walk forward (js_event's Y axis is negative upwards).
  write_event(fd, JS_EVENT_AXIS, 1, -32767);
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  std::size_t forward_records = 0;
  while (std::chrono::steady_clock::now() < deadline && forward_records < 20) {
    std::this_thread::sleep_for(200ms);
    write_event(fd, JS_EVENT_AXIS, 1, -32767);
    if (!std::filesystem::exists(log)) continue;
    forward_records = 0;
    for (const auto& r : training::read_training_log(log).records) {
      forward_records += r.forward > 0.95 && std::abs(r.turn) < 0.05;
    }
  }
  close(fd);  // the joystick goes away: the teleop stops the robot and leaves
  const auto code = teleop->wait_for(10s);
  sim->signal(SIGINT);
  sim->wait_for(10s);
  EXPECT_GE(forward_records, 20u) << read_file(run.dir + "/teleop.log");
  ASSERT_TRUE(code) << read_file(run.dir + "/teleop.log");
  EXPECT_EQ(*code, 1) << "a lost joystick is an error exit\n" << read_file(run.dir + "/teleop.log");
  EXPECT_NE(read_file(run.dir + "/teleop.log").find("stopping the robot"), std::string::npos)
      << read_file(run.dir + "/teleop.log");
}

// `tacit-teleop --play`: the scripted trainer drives its robot in the episodes an eval runs
// (to measure the trainer itself), never resetting or stopping the sim, and leaves when the
// sim has finished. Here the get-object trainer, acting on the robot's belief, plays three
// episodes of eval_get_object with a trainee as r1.
TEST(Training, APlayingDemonstratorDrivesAnEvalsEpisodesAndNeverEndsThem) {
  TrainingRun run;
  std::string scenario = read_file(deploy_dir() + "/scenarios/eval_get_object.yaml");
  const std::string learnt = "config: agents/learnt_get_object.yaml";
  const auto at = scenario.find(learnt);
  ASSERT_NE(at, std::string::npos);
  scenario.replace(at, learnt.size(), "config: " + deploy_dir() + "/agents/trainee.yaml");
  const std::string copy = run.dir + "/play_get_object.yaml";
  std::ofstream(copy) << scenario;
  const std::string log = run.dir + "/get_object.csv";
  auto teleop =
      run.teleop({"--behavior", "get_object", "--play", "--sees", "belief", "--log", log});
  const std::string out = run.dir + "/eval";
  ChildProcess eval(
      {deploy_dir() + "/tacit", "eval", copy, "--episodes", "3", "--seed", "1", "--out", out},
      run.env(), run.dir + "/eval.log");
  const auto code = eval.wait_for(180s);
  ASSERT_TRUE(code) << read_file(run.dir + "/eval.log");
  ASSERT_EQ(*code, 0) << read_file(run.dir + "/eval.log");
  // The eval's three episodes, each ended by the eval (the ball reached or the timeout), none
  // by a reset of the trainer's.
  std::istringstream csv(read_file(out + "/episodes.csv"));
  std::string line;
  std::getline(csv, line);
  int episodes = 0, reached = 0;
  while (std::getline(csv, line)) {
    ++episodes;
    reached += line.find(",goal,") != std::string::npos;
  }
  EXPECT_EQ(episodes, 3) << read_file(out + "/episodes.csv");
  EXPECT_GE(reached, 1) << read_file(out + "/episodes.csv");
  // The trainer leaves by itself once the sim has finished, and what it drove is recorded.
  const auto teleop_code = teleop->wait_for(30s);
  ASSERT_TRUE(teleop_code) << read_file(run.dir + "/teleop.log");
  EXPECT_EQ(*teleop_code, 0) << read_file(run.dir + "/teleop.log");
  const training::TrainingLog read = training::read_training_log(log);
  EXPECT_GT(read.records.size(), 10u);
  std::set<std::uint64_t> seen_episodes;
  for (const auto& r : read.records) seen_episodes.insert(r.episode);
  EXPECT_LE(seen_episodes.size(), 3u) << "the trainer started episodes of its own";
}

// The scripted trainer's first command waits for the robot's teleop reader. When none comes
// (here the test plays r1 in the sim, answering every tick, but has no teleop reader), the
// trainer says what it waited for in one line and exits non-zero; it used to send its
// commands into the void and train nothing for as long as it was told to.
TEST(Training, ADemonstratorWhoseRobotNeverListensSaysSoAndExitsNonZero) {
  TrainingRun run;
  contract::Participant robot({.name = "test_r1", .domain_id = run.domain});
  StandInAgent r1(robot, "r1");
  ChildProcess sim({build_dir() + "/bin/tacit-sim", "--scenario",
                    deploy_dir() + "/scenarios/train_get_object.yaml", "--log-level", "warn"},
                   run.env(), run.dir + "/sim.log");
  auto teleop =
      run.teleop({"--behavior", "get_object", "--log", run.dir + "/g.csv", "--duration-s", "3000"});
  std::optional<int> code;
  const auto deadline = std::chrono::steady_clock::now() + 40s;
  while (!code && std::chrono::steady_clock::now() < deadline) {
    r1.answer();
    if (!teleop->running()) code = teleop->wait_for(0ms);
    std::this_thread::sleep_for(1ms);
  }
  sim.signal(SIGINT);
  EXPECT_TRUE(sim.wait_for(10s));
  const std::string log = read_file(run.dir + "/teleop.log");
  ASSERT_TRUE(code) << "the trainer went on without its robot's reader\n" << log;
  EXPECT_EQ(*code, 1) << log;
  EXPECT_NE(log.find("no reader of " + contract::topic_name(topics::kTeleop, "r1")),
            std::string::npos)
      << log;
}

// A person's trainer (joystick or keyboard) used to send commands whether or not the robot's
// agent listened, and said nothing. It now says it is waiting for the robot, and gives up after
// --wait-for-robot-s with one line (here a joystick and no agent at all).
TEST(Training, AJoystickWhoseRobotNeverListensSaysSoAndExitsNonZero) {
  TrainingRun run;
  const std::string fifo = run.dir + "/js0";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  auto teleop = run.teleop({"--behavior", "go_sideline", "--source", "joystick", "--device", fifo,
                            "--log", run.dir + "/g.csv", "--wait-for-robot-s", "3"});
  const int fd = open(fifo.c_str(), O_WRONLY);  // waits for the teleop to open it
  ASSERT_GE(fd, 0) << std::strerror(errno);
  write_event(fd, JS_EVENT_AXIS, 1, -32767);
  const auto code = teleop->wait_for(30s);
  close(fd);
  const std::string log = read_file(run.teleop_log());
  ASSERT_TRUE(code) << "the trainer went on driving a robot nobody listened for\n" << log;
  EXPECT_EQ(*code, 1) << log;
  const std::string topic = contract::topic_name(topics::kTeleop, "r1");
  EXPECT_NE(log.find("waiting for robot r1's agent to listen on " + topic), std::string::npos)
      << log;
  EXPECT_NE(log.find("no reader of " + topic + " (robot r1's agent) matched within 3 s;"),
            std::string::npos)
      << log;
}

// A pseudo-terminal for the keyboard trainer's standard input; the test keeps the slave open
// to read the terminal's settings.
struct Terminal {
  int master = -1, slave = -1;
  termios before{};
  Terminal() {
    EXPECT_EQ(openpty(&master, &slave, nullptr, nullptr, nullptr), 0) << std::strerror(errno);
    before = settings();
  }
  ~Terminal() {
    close(master);
    close(slave);
  }
  termios settings() const {
    termios t{};
    EXPECT_EQ(tcgetattr(slave, &t), 0);
    return t;
  }
  bool raw() const { return (settings().c_lflag & (ICANON | ECHO)) == 0; }
  bool as_before() const {
    const termios t = settings();
    return t.c_iflag == before.c_iflag && t.c_oflag == before.c_oflag &&
           t.c_lflag == before.c_lflag && std::memcmp(t.c_cc, before.c_cc, sizeof t.c_cc) == 0;
  }
  void type(const std::string& keys) const {
    ASSERT_EQ(write(master, keys.data(), keys.size()), static_cast<ssize_t>(keys.size()));
  }
};

// Types "w" on the trainer's terminal until a forward command in training mode reaches the
// robot's reader; false if none has within `timeout`.
template <typename Reader>
bool drives_forward(const Terminal& terminal, Reader& teleop_in,
                    std::chrono::milliseconds timeout) {
  bool forward = false;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!forward && std::chrono::steady_clock::now() < deadline) {
    terminal.type("w");
    std::this_thread::sleep_for(50ms);
    teleop_in.take([&](const msg::TeleopCommand& c) {
      forward = forward || (c.training() && c.forward() > 0.9f);
    });
  }
  return forward;
}

// The keyboard trainer whose robot never listens exits 1 like the joystick's, and leaves the
// terminal as it found it.
TEST(Training, AKeyboardWhoseRobotNeverListensExitsNonZeroAndRestoresTheTerminal) {
  TrainingRun run;
  Terminal terminal;
  ASSERT_FALSE(terminal.raw());
  auto teleop = run.teleop({"--behavior", "get_object", "--source", "keyboard", "--log",
                            run.dir + "/g.csv", "--wait-for-robot-s", "5"},
                           terminal.slave);
  ASSERT_TRUE(run.teleop_says(*teleop, "waiting for robot r1's agent", 20s))
      << read_file(run.teleop_log());
  EXPECT_TRUE(terminal.raw()) << "the trainer's terminal is not raw: the restore check below "
                                 "would mean nothing";
  const auto code = teleop->wait_for(30s);
  const std::string log = read_file(run.teleop_log());
  ASSERT_TRUE(code) << log;
  EXPECT_EQ(*code, 1) << log;
  EXPECT_NE(log.find("matched within 5 s;"), std::string::npos) << log;
  EXPECT_TRUE(terminal.as_before());
}

// A person at the keyboard is told when the robot's agent listens and when it stops; keys reach
// the robot in between, and quitting leaves the terminal as it was.
TEST(Training, AKeyboardTrainerSaysWhenItsRobotListensAndWhenItStops) {
  TrainingRun run;
  Terminal terminal;
  auto teleop = run.teleop({"--behavior", "get_object", "--source", "keyboard", "--log",
                            run.dir + "/g.csv", "--wait-for-robot-s", "120"},
                           terminal.slave);
  ASSERT_TRUE(run.teleop_says(*teleop, "waiting for robot r1's agent", 20s))
      << read_file(run.teleop_log());
  contract::Participant robot({.name = "test_r1", .domain_id = run.domain});
  auto teleop_in = robot.reader(topics::kTeleop, "r1");
  ASSERT_TRUE(run.teleop_says(*teleop, "robot r1's agent is listening", 30s))
      << read_file(run.teleop_log());
  EXPECT_TRUE(drives_forward(terminal, *teleop_in, 20s)) << "no forward command reached the robot\n"
                                                         << read_file(run.teleop_log());
  robot.close(teleop_in);
  EXPECT_TRUE(run.teleop_says(
      *teleop,
      "robot r1's agent stopped listening on " + contract::topic_name(topics::kTeleop, "r1"), 30s))
      << read_file(run.teleop_log());
  terminal.type("x");
  const auto code = teleop->wait_for(10s);
  ASSERT_TRUE(code) << read_file(run.teleop_log());
  EXPECT_EQ(*code, 0) << read_file(run.teleop_log());
  EXPECT_TRUE(terminal.as_before());
}

// A keyboard trainer whose terminal hangs up (or that gets `kill -HUP`) shuts down as on
// Ctrl-C: the terminal is put back, and its last command, stop and leave training mode, is
// delivered before it exits (before, SIGHUP's default action killed it with the terminal raw
// and the robot walking on its last command until that went stale).
TEST(Training, AKeyboardTrainerHungUpRestoresTheTerminalAndStopsItsRobot) {
  TrainingRun run;
  Terminal terminal;
  contract::Participant robot({.name = "test_r1", .domain_id = run.domain});
  auto teleop_in = robot.reader(topics::kTeleop, "r1");
  auto teleop = run.teleop({"--behavior", "get_object", "--source", "keyboard", "--log",
                            run.dir + "/g.csv", "--wait-for-robot-s", "120"},
                           terminal.slave);
  msg::TeleopCommand last;
  ASSERT_TRUE(drives_forward(terminal, *teleop_in, 30s)) << "no forward command reached the robot\n"
                                                         << read_file(run.teleop_log());
  ASSERT_TRUE(terminal.raw());
  teleop->signal(SIGHUP);
  const auto code = teleop->wait_for(20s);
  ASSERT_TRUE(code) << read_file(run.teleop_log());
  EXPECT_FALSE(teleop->killed_by_signal()) << "SIGHUP's default action ended it";
  EXPECT_EQ(*code, 0) << read_file(run.teleop_log());
  EXPECT_TRUE(terminal.as_before()) << "the terminal was left raw";
  const std::string log = read_file(run.teleop_log());
  EXPECT_EQ(log.find("did not acknowledge the last (stop) command"), std::string::npos) << log;
  int taken = 0;
  teleop_in->take([&](const msg::TeleopCommand& c) {
    last = c;
    ++taken;
  });
  ASSERT_GT(taken, 0) << "no command after the hang-up";
  EXPECT_FALSE(last.training()) << "the last command left the robot in training mode";
  EXPECT_EQ(last.forward(), 0.0f);
  EXPECT_EQ(last.strafe(), 0.0f);
  EXPECT_EQ(last.turn(), 0.0f);
}

// A demonstrator with no sim, or with a sim that never leaves its warm-up (no agent for the
// robot, so the lockstep sim waits for it), used to wait silently for ever. It now gives up
// after --wait-for-sim-s with one line saying what it waited for.
TEST(Training, ADemonstratorWithNoEpisodeToPlaySaysSoAndExitsNonZero) {
  TrainingRun run;
  const auto exit_code = [&](ChildProcess& teleop) -> std::optional<int> {
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (teleop.running() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(10ms);
    }
    if (teleop.running()) return std::nullopt;
    return teleop.wait_for(0ms);
  };
  const std::string waited = "no episode on " + contract::topic_name(topics::kSimTruth, "r1");
  {
    auto teleop = run.teleop(
        {"--behavior", "get_object", "--log", run.dir + "/a.csv", "--wait-for-sim-s", "2"});
    const auto code = exit_code(*teleop);
    const std::string log = read_file(run.dir + "/teleop.log");
    ASSERT_TRUE(code) << "the trainer went on waiting with no sim\n" << log;
    EXPECT_EQ(*code, 1) << log;
    EXPECT_NE(log.find(waited + " within 2 s (nothing heard on it)"), std::string::npos) << log;
  }
  ChildProcess sim({build_dir() + "/bin/tacit-sim", "--scenario",
                    deploy_dir() + "/scenarios/train_get_object.yaml", "--log-level", "warn"},
                   run.env(), run.dir + "/sim.log");
  auto teleop = run.teleop(
      {"--behavior", "get_object", "--log", run.dir + "/b.csv", "--wait-for-sim-s", "4"});
  const auto code = exit_code(*teleop);
  sim.signal(SIGINT);
  EXPECT_TRUE(sim.wait_for(10s));
  const std::string log = read_file(run.dir + "/teleop.log");
  ASSERT_TRUE(code) << "the trainer went on waiting for a sim with no agent\n" << log;
  EXPECT_EQ(*code, 1) << log;
  EXPECT_NE(log.find(waited + " within 4 s"), std::string::npos) << log;
}

// Training samples are reliable and volatile: one the robot sent before the recorder's reader
// matched was lost, and nobody counted it (the recorder counts gaps after its first sample).
// The robot now waits for a recorder when training starts. Here the test is a trainer whose
// recorder comes 0.3 s after its first command: it still gets the robot's first sample.
TEST(Training, SamplesTheRobotSendsBeforeTheRecorderMatchesAreNotLost) {
  TrainingRun run;
  auto sim = run.launch("train_get_object.yaml");
  contract::Participant trainer({.name = "test_trainer", .domain_id = run.domain});
  auto teleop_out = trainer.writer(topics::kTeleop, "r1");
  ASSERT_TRUE(teleop_out.wait_for_reader(60000ms)) << read_file(run.dir + "/launch.log");
  std::uint32_t seq = 0;
  const auto command = [&] {  // a person's command: tick 0, the robot takes the newest
    msg::TeleopCommand c;
    c.robot_id("r1");
    c.sequence_number(++seq);
    c.tick(0);
    c.stamp(
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count());
    c.training(true);
    c.behavior("get_object");
    c.forward(0.5f);
    teleop_out.write(c);
  };
  for (int i = 0; i < 6; ++i) {
    command();
    std::this_thread::sleep_for(50ms);
  }
  auto samples = trainer.reader(topics::kTrainingSample, "r1");
  std::vector<std::uint64_t> received;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (received.size() < 20 && std::chrono::steady_clock::now() < deadline) {
    command();
    samples->take([&](const msg::TrainingSample& s) { received.push_back(s.sequence_number()); });
    std::this_thread::sleep_for(50ms);
  }
  sim->signal(SIGINT);
  EXPECT_TRUE(sim->wait_for(10s));
  ASSERT_GE(received.size(), 20u) << read_file(run.dir + "/launch.log");
  EXPECT_EQ(received.front(), 1u) << "the robot's samples before the recorder matched were lost";
  for (std::size_t i = 1; i < received.size(); ++i) {
    ASSERT_EQ(received[i], received[i - 1] + 1) << "a sample was lost after #" << received[i - 1];
  }
}

}  // namespace
}  // namespace tacit::testing
