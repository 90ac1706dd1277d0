// Training end to end, as separate processes: the scripted demonstrator or a joystick (a
// FIFO of struct js_event records) drives a robot in training mode; the recorder's log
// stays readable when the recorder is killed with SIGKILL mid-run.

#include <gtest/gtest.h>
#include <linux/joystick.h>
#include <sys/stat.h>

#include <cstring>

#include "domain.hpp"
#include "process.hpp"
#include "tacit/training/training_log.hpp"

namespace tacit::testing {
namespace {

using namespace std::chrono_literals;

struct TrainingRun {
  int domain = claim_domain(101);
  std::string dir;
  TrainingRun() {
    dir = (std::filesystem::temp_directory_path() /
           ("tacit_train_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name()))
              .string();
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  std::map<std::string, std::string> env() const {
    return {{"TACIT_DOMAIN_ID", std::to_string(domain)}, {"TACIT_BUILD_DIR", build_dir()}};
  }
  std::unique_ptr<ChildProcess> launch(const std::string& scenario) const {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{deploy_dir() + "/tacit", "launch",
                                 deploy_dir() + "/scenarios/" + scenario, "--log-level", "warn"},
        env(), dir + "/launch.log");
  }
  std::unique_ptr<ChildProcess> teleop(std::vector<std::string> args) const {
    std::vector<std::string> argv = {build_dir() + "/bin/tacit-teleop", "--robot", "r1"};
    argv.insert(argv.end(), args.begin(), args.end());
    return std::make_unique<ChildProcess>(argv, env(), dir + "/teleop.log");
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
  // is not training and is not recorded (it exists or not depending on timing).
  ASSERT_EQ(read.records.front().seq, 1u);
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

}  // namespace
}  // namespace tacit::testing
