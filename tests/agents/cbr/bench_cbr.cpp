// CBR retrieval figures (issue 3 targets):
//   cbr.query_ns.shipped   ns per decide() on a realistic get_object case-base   (< 1000)
//   cbr.query_us.1m        us per exact nearest-neighbour query, 1M 4-input cases (< 2000)
//   cbr.vs_nanoflann.1m    our time / nanoflann's, same data and queries, same run (<= 1.0)
// Each figure is timed here with steady_clock and published as a counter, so the JSON
// holds the figure itself.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nanoflann.hpp>
#include <random>
#include <vector>

#include "tacit/cbr/builder.hpp"
#include "tacit/cbr/learnt_behavior.hpp"
#include "tacit/cbr/retrieval.hpp"

namespace {

using namespace tacit;
using namespace tacit::cbr;
using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// There is no shipped case-base yet, so this builds one the way `tacit-casebase build`
// would, from a deterministic stand-in for a get_object training session: a trainer
// drives the robot to the ball from varied starts on the 2.0 x 1.5 m field, every 100 ms,
// steering with some lag and noise, then the paper's filtering and clustering run.
CaseBase realistic_get_object_case_base() {
  constexpr double kSpeedMS = 0.15;  // an ERS-7 walks at about this speed
  constexpr double kTurnRadS = 0.6;
  constexpr int kRuns = 3;
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> ux(-0.9, 0.9), uy(-0.65, 0.65), uth(-kPi, kPi);
  std::normal_distribution<double> noise(0.0, 0.08);
  std::vector<Sample> samples;
  for (int run = 0; run < kRuns; ++run) {
    Pose2 robot{ux(rng), uy(rng), uth(rng)};
    const Vec2 ball{ux(rng), uy(rng)};
    double turn = 0, forward = 0;
    for (int step = 0; step < 200; ++step) {
      const Situation s{.robot = robot, .object1 = ball};
      const InputVector in = compute_inputs(Behavior::kGetObject, s);
      if (in[0] < 12) break;  // reached the ball
      // A person turns first and drives once roughly facing the ball; the sticks are
      // moved in steps, so commands repeat for a while (what makes clustering work).
      const double want_turn = std::clamp(in[1] / 60.0, -1.0, 1.0);
      const double want_forward = std::abs(in[1]) < 35 ? std::clamp(in[0] / 60.0, 0.3, 1.0) : 0.1;
      if (step % 5 == 0) {
        turn = std::clamp(std::round((want_turn + noise(rng)) * 2) / 2, -1.0, 1.0);
        forward = std::clamp(std::round((want_forward + noise(rng)) * 2) / 2, 0.0, 1.0);
      }
      samples.push_back({in, Output{forward, 0, turn, 0}});
      robot.theta = wrap_angle(robot.theta + turn * kTurnRadS * 0.1);
      robot.x += forward * kSpeedMS * 0.1 * std::cos(robot.theta);
      robot.y += forward * kSpeedMS * 0.1 * std::sin(robot.theta);
    }
  }
  return build_case_base(Behavior::kGetObject, samples, {});
}

void BM_QueryShipped(benchmark::State& state) {
  const CaseBase cb = realistic_get_object_case_base();
  const LearntBehavior behavior(cb);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> rho(0, 250), theta(-180, 180);
  std::vector<InputVector> queries(4096);
  for (auto& q : queries) q = InputVector{{rho(rng), theta(rng), 0, 0}, 2};
  double total_s = 0;
  std::uint64_t n = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (const auto& q : queries) benchmark::DoNotOptimize(behavior.decide(q));
    total_s += seconds(Clock::now() - t0);
    n += queries.size();
  }
  state.counters["cbr.query_ns.shipped"] = 1e9 * total_s / static_cast<double>(n);
  state.counters["raw_samples"] = static_cast<double>(cb.counts.raw);
  state.counters["cases"] = static_cast<double>(cb.cases.size());
}
BENCHMARK(BM_QueryShipped)->Unit(benchmark::kMillisecond);

// 1,000,000 uniform 4-input cases (like defend_object, cm), and uniform queries; seeded.
constexpr std::size_t kMillion = 1'000'000;
constexpr std::size_t kDims = 4;
constexpr std::size_t kQueries = 20'000;

struct MillionData {
  std::vector<double> points;   // row-major
  std::vector<double> queries;  // row-major
  NearestNeighborIndex index;
  MillionData() {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-200.0, 200.0);
    points.resize(kMillion * kDims);
    for (double& v : points) v = u(rng);
    queries.resize(kQueries * kDims);
    for (double& v : queries) v = u(rng);
    const DimensionSpec dims[kDims] = {};
    index = NearestNeighborIndex(points, dims);
  }
  std::span<const double> query(std::size_t i) const {
    return std::span(queries).subspan(i * kDims, kDims);
  }
};

const MillionData& million() {
  static const MillionData data;
  return data;
}

void BM_Query1M(benchmark::State& state) {
  const MillionData& data = million();
  double total_s = 0;
  std::uint64_t n = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < kQueries; ++i)
      benchmark::DoNotOptimize(data.index.nearest(data.query(i)));
    total_s += seconds(Clock::now() - t0);
    n += kQueries;
  }
  state.counters["cbr.query_us.1m"] = 1e6 * total_s / static_cast<double>(n);
}
BENCHMARK(BM_Query1M)->Unit(benchmark::kMillisecond);

// nanoflann's dataset adaptor over the same row-major array.
struct Cloud {
  const std::vector<double>* points;
  std::size_t kdtree_get_point_count() const { return points->size() / kDims; }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*points)[i * kDims + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using NanoTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, kDims>;

void BM_VsNanoflann1M(benchmark::State& state) {
  const MillionData& data = million();
  const Cloud cloud{&data.points};
  // nanoflann's defaults (leaf_max_size 10), the fastest of its metrics for few dims.
  const NanoTree nano(kDims, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  const auto nano_nearest = [&](std::span<const double> q, std::uint32_t& idx, double& d2) {
    nanoflann::KNNResultSet<double, std::uint32_t> result(1);
    result.init(&idx, &d2);
    nano.findNeighbors(result, q.data(), nanoflann::SearchParams());
  };
  // Same answers: same nearest point, or (a tie) the same distance.
  for (std::size_t i = 0; i < kQueries; ++i) {
    const Match ours = data.index.nearest(data.query(i));
    std::uint32_t idx = 0;
    double d2 = 0;
    nano_nearest(data.query(i), idx, d2);
    const double theirs = std::sqrt(d2);
    if (ours.index != idx && std::abs(ours.distance - theirs) > 1e-12 * (1 + theirs)) {
      state.SkipWithError("tacit and nanoflann disagree on a nearest neighbour");
      return;
    }
  }
  double ours_s = 0, nano_s = 0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    for (std::size_t i = 0; i < kQueries; ++i)
      benchmark::DoNotOptimize(data.index.nearest(data.query(i)));
    ours_s += seconds(Clock::now() - t0);
    t0 = Clock::now();
    for (std::size_t i = 0; i < kQueries; ++i) {
      std::uint32_t idx = 0;
      double d2 = 0;
      nano_nearest(data.query(i), idx, d2);
      benchmark::DoNotOptimize(idx);
      benchmark::DoNotOptimize(d2);
    }
    nano_s += seconds(Clock::now() - t0);
  }
  const double runs = static_cast<double>(state.iterations() * kQueries);
  state.counters["cbr.vs_nanoflann.1m"] = ours_s / nano_s;
  state.counters["ours_us"] = 1e6 * ours_s / runs;
  state.counters["nanoflann_us"] = 1e6 * nano_s / runs;
}
BENCHMARK(BM_VsNanoflann1M)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
