// Particle filter figures: the cost of one update with 1000 particles, and the steady-state
// accuracy against the small simulated robot (sim_robot.hpp) with default params and noise.
// Targets: pf.update_us < 100, pf.error_cm_mean < 5, pf.heading_error_deg_mean < 3.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "sim_robot.hpp"
#include "tacit/localization/particle_filter.hpp"

namespace tacit::localization {
namespace {

// One step: predict + correct with 6 landmark sightings + resampling/injection as it happens.
void BM_pf_update(benchmark::State& state) {
  const FieldModel field = FieldModel::standard();
  sim::SimRobot robot(field, sim::SimRobotConfig::all_landmarks_visible());
  ParticleFilterParams params;
  params.num_particles = static_cast<int>(state.range(0));
  ParticleFilter pf(field, params);
  // Pre-computed inputs (20 min of walking), so only the filter is timed.
  const Pose2 start = robot.pose();
  std::vector<sim::SimStep> steps;
  for (int k = 0; k < 12000; ++k) steps.push_back(robot.step());
  pf.reset_around(start, 0.05, 0.05);
  std::size_t next = 0;
  double total_us = 0;
  for (auto _ : state) {
    const sim::SimStep& s = steps[next];
    const auto t0 = std::chrono::steady_clock::now();
    pf.predict(s.odometry);
    pf.correct(s.observations);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(pf.weights().data());
    const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    total_us += us;
    state.SetIterationTime(us * 1e-6);
    if (++next == steps.size()) {  // walk again from the start, with a matching cloud
      next = 0;
      pf.reset_around(start, 0.05, 0.05);
    }
  }
  state.counters["pf.update_us"] = total_us / static_cast<double>(state.iterations());
  state.counters["particles"] = static_cast<double>(pf.size());
  state.counters["observations"] = static_cast<double>(steps.front().observations.size());
}
BENCHMARK(BM_pf_update)->Arg(1000)->UseManualTime()->Unit(benchmark::kMicrosecond);

// estimate(): mean, circular mean heading and covariance, called once per control period.
void BM_pf_estimate(benchmark::State& state) {
  const FieldModel field = FieldModel::standard();
  ParticleFilter pf(field, ParticleFilterParams{});
  pf.reset_around({0.2, 0.1, 3.0}, 0.05, 0.1);
  for (auto _ : state) {
    const PoseEstimateWithCovariance e = pf.estimate();
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_pf_estimate)->Unit(benchmark::kMicrosecond);

// Steady-state accuracy: from reset_uniform(), 5 s to converge, then 120 s of walking with
// the panning-head camera (56.9 deg FOV, +-69 deg pan over 2 s, 3 m range, 5 % range and
// 2 deg bearing noise) and 5 % odometry noise; default params. Mean over a few seeds.
void BM_pf_accuracy(benchmark::State& state) {
  constexpr int kSeeds = 5;
  constexpr int kConvergeSteps = 50;   // 5 s
  constexpr int kMeasureSteps = 1200;  // 120 s
  const FieldModel field = FieldModel::standard();
  sim::AccuracyTally tally;
  for (auto _ : state) {
    tally.clear();
    for (int seed = 0; seed < kSeeds; ++seed) {
      sim::SimRobotConfig robot_config;
      robot_config.seed = 1000 + static_cast<std::uint64_t>(seed);
      sim::SimRobot robot(field, robot_config);
      ParticleFilterParams params;
      params.seed = 1 + static_cast<std::uint64_t>(seed);
      ParticleFilter pf(field, params);
      pf.reset_uniform();
      for (int k = 0; k < kConvergeSteps + kMeasureSteps; ++k) {
        const sim::SimStep s = robot.step();
        pf.predict(s.odometry);
        pf.correct(s.observations);
        if (k < kConvergeSteps) continue;
        tally.add(pf.estimate().pose, robot.pose());
      }
    }
  }
  state.counters["pf.error_cm_mean"] = tally.error_cm_mean();
  state.counters["pf.heading_error_deg_mean"] = tally.heading_error_deg_mean();
  state.counters["pf.error_cm_p95"] = tally.error_cm_p95();
  state.counters["pf.error_cm_max"] = tally.error_cm_max();
}
BENCHMARK(BM_pf_accuracy)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tacit::localization

BENCHMARK_MAIN();
