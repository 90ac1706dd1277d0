// The lockstep hand-off over DDS, as the sim bridge and an agent do it every tick: a camera
// sensing sample (208 x 160 BGR, 100 KB) out, the robot's motion command back, between two
// processes on the shipped localhost profile (a forked child plays the agent; in one process
// Fast DDS would deliver intra-process and skip the transports).
// Figures: dds.sensing_command_round_trip_us (wall), dds.round_trip_cpu_us (both processes'
// CPU per round trip) and dds.round_trip_csw (their voluntary context switches per round trip).

#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "tacit/contract/dds.hpp"

namespace tacit::contract {
namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kRobot = "r1";

// The child: answers every sensing sample with a command for its tick, until killed.
[[noreturn]] void agent_side() {
  Participant participant({.name = "tacit_bench_agent"});
  auto sensing = participant.reader(topics::kSensing, kRobot);
  auto cmd_out = participant.writer(topics::kCommand, kRobot);
  DataWaiter waiter;
  waiter.attach(*sensing);
  msg::MotionCommand cmd;
  cmd.robot_id(kRobot);
  for (;;) {
    waiter.wait(std::chrono::microseconds(200000));
    sensing->take([&](const msg::RobotSensing& s) {
      cmd.tick(s.tick());
      cmd.stamp(s.stamp());
      cmd_out.write(cmd);
    });
  }
}

struct Usage {
  double cpu_s = 0;
  long csw = 0;
};
Usage usage(int who) {
  rusage u{};
  getrusage(who, &u);
  return {static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
              1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec),
          u.ru_nvcsw};
}

void BM_sensing_command_round_trip(benchmark::State& state) {
  // A domain of its own (TACIT_DOMAIN_ID if set; else 230, outside the evaluations' 120-219
  // and beside deploy/bench.sh's 231), so a running evaluation is not disturbed.
  if (!std::getenv("TACIT_DOMAIN_ID")) setenv("TACIT_DOMAIN_ID", "230", 1);
  const pid_t child = fork();
  if (child == 0) agent_side();
  double cpu_s = 0, wall_s = 0;
  long csw = 0;
  std::uint64_t trips = 0;
  {
    Participant participant({.name = "tacit_bench_sim"});
    auto sensing_out = participant.writer(topics::kSensing, kRobot);
    auto cmd_in = participant.reader(topics::kCommand, kRobot);
    DataWaiter waiter;
    waiter.attach(*cmd_in);
    msg::RobotSensing s;
    s.robot_id(kRobot);
    s.image().width(208);
    s.image().height(160);
    s.image().encoding(msg::IMAGE_ENCODING_BGR8);
    s.image().data().assign(208 * 160 * 3, 90);
    std::uint64_t tick = 1;
    // One answered tick: resent (as the sim does) while the agent is not matched yet.
    auto trip = [&] {
      s.tick(tick);
      s.stamp(0.1 * static_cast<double>(tick));
      sensing_out.write(s);
      bool answered = false;
      auto asked = Clock::now();
      while (!answered) {
        waiter.wait(std::chrono::microseconds(5000));
        cmd_in->take([&](const msg::MotionCommand& c) { answered |= c.tick() == tick; });
        if (!answered && Clock::now() - asked > std::chrono::milliseconds(40)) {
          sensing_out.write(s);
          asked = Clock::now();
        }
      }
      ++tick;
    };
    for (int k = 0; k < 50; ++k) trip();  // discovery and warm-up
    const Usage self0 = usage(RUSAGE_SELF);
    const auto t0 = Clock::now();
    for (auto _ : state) {
      trip();
      ++trips;
    }
    wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    const Usage self1 = usage(RUSAGE_SELF);
    cpu_s += self1.cpu_s - self0.cpu_s;
    csw += self1.csw - self0.csw;
  }
  // The child's share: everything it used (its warm-up included, a small part of the run).
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  const Usage children = usage(RUSAGE_CHILDREN);
  cpu_s += children.cpu_s;
  csw += children.csw;
  const double n = static_cast<double>(trips);
  state.counters["dds.sensing_command_round_trip_us"] = 1e6 * wall_s / n;
  state.counters["dds.round_trip_cpu_us"] = 1e6 * cpu_s / n;
  state.counters["dds.round_trip_csw"] = static_cast<double>(csw) / n;
}
BENCHMARK(BM_sensing_command_round_trip)->Iterations(3000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tacit::contract

BENCHMARK_MAIN();
