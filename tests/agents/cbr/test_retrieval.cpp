// Retrieval: the k-d tree gives the exact nearest neighbour (same as a brute-force scan and
// as an independent reference here), with angle dims wrapping; and reuse.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <random>

#include "allocation_counter.hpp"
#include "tacit/cbr/builder.hpp"
#include "tacit/cbr/learnt_behavior.hpp"
#include "tacit/cbr/retrieval.hpp"
#include "tacit/units.hpp"

namespace tacit::cbr {
namespace {

// Independent reference: scaled Euclidean distance with wrapped angle differences.
double reference_distance(std::span<const double> a, std::span<const double> b,
                          std::span<const DimensionSpec> dims) {
  double d2 = 0;
  for (std::size_t d = 0; d < dims.size(); ++d) {
    const double diff = dims[d].angle ? wrap_deg(a[d] - b[d]) : a[d] - b[d];
    d2 += (diff / dims[d].scale) * (diff / dims[d].scale);
  }
  return std::sqrt(d2);
}

struct RandomCase {
  std::size_t dims;
  std::size_t points;
  unsigned angle_mask;  // bit d: dim d is an angle
  bool scaled;
};

class RetrievalMatchesBruteForce : public ::testing::TestWithParam<RandomCase> {};

TEST_P(RetrievalMatchesBruteForce, OnRandomData) {
  const RandomCase& rc = GetParam();
  std::mt19937_64 rng(rc.dims * 1000 + rc.points + rc.angle_mask);
  std::uniform_real_distribution<double> coord(-250, 250), angle(-180, 180), scale(0.25, 4);
  std::vector<DimensionSpec> dims(rc.dims);
  for (std::size_t d = 0; d < rc.dims; ++d) {
    dims[d].angle = (rc.angle_mask >> d) & 1u;
    dims[d].scale = rc.scaled ? scale(rng) : 1.0;
  }
  const auto draw = [&](std::size_t d) { return dims[d].angle ? angle(rng) : coord(rng); };
  std::vector<double> points;
  for (std::size_t i = 0; i < rc.points; ++i) {
    for (std::size_t d = 0; d < rc.dims; ++d) points.push_back(draw(d));
  }
  // Some exact duplicates.
  const std::vector<double> first(points.begin(), points.begin() + static_cast<long>(rc.dims));
  for (std::size_t i = 0; i + 1 < rc.points / 10; ++i) {
    points.insert(points.end(), first.begin(), first.end());
  }
  const NearestNeighborIndex index(points, dims, {.leaf_size = 4, .brute_force_below = 8});
  const std::size_t n = points.size() / rc.dims;
  ASSERT_EQ(index.size(), n);
  EXPECT_EQ(index.uses_tree(), n >= 8);

  std::uniform_real_distribution<double> seam(170, 190);
  for (int t = 0; t < 400; ++t) {
    std::vector<double> q(rc.dims);
    for (std::size_t d = 0; d < rc.dims; ++d) {
      q[d] = draw(d);
      if (dims[d].angle && t % 3 == 0) q[d] = seam(rng) * (t % 2 ? 1 : -1);  // near the seam,
      if (!dims[d].angle && t % 7 == 0) q[d] *= 2;                           // and outside the data
    }
    const Match tree = index.nearest(q);
    const Match scan = index.nearest_brute_force(q);
    ASSERT_TRUE(tree.found());
    ASSERT_TRUE(scan.found());
    // Reference by a plain loop over the original rows.
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      best = std::min(best,
                      reference_distance(q, std::span(points).subspan(i * rc.dims, rc.dims), dims));
    }
    const double tol = 1e-9 * (1 + best);
    EXPECT_NEAR(tree.distance, best, tol) << "query " << t;
    EXPECT_NEAR(scan.distance, best, tol) << "query " << t;
    EXPECT_NEAR(
        reference_distance(q, std::span(points).subspan(tree.index * rc.dims, rc.dims), dims),
        tree.distance, tol);
    if (tree.index != scan.index) {  // a tie
      EXPECT_NEAR(tree.distance, scan.distance, tol);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Retrieval, RetrievalMatchesBruteForce,
    ::testing::Values(RandomCase{1, 500, 0, false}, RandomCase{1, 500, 1, true},
                      RandomCase{2, 5, 2, false}, RandomCase{2, 70, 2, false},
                      RandomCase{2, 3000, 2, true}, RandomCase{2, 3000, 3, true},
                      RandomCase{3, 2000, 1, false}, RandomCase{3, 2000, 0, true},
                      RandomCase{4, 20000, 0, false}, RandomCase{4, 5000, 5, true},
                      RandomCase{4, 3000, 15, true}));

TEST(Retrieval, AngleSeam) {
  // O_theta 179 and -150: a query at -179 is 2 deg from the first across the seam.
  const std::vector<double> points = {50, 179, 50, -150, 80, 0};
  const DimensionSpec dims[] = {{1, false}, {1, true}};
  for (std::size_t brute_below : {0, 100}) {
    const NearestNeighborIndex index(points, dims,
                                     {.leaf_size = 1, .brute_force_below = brute_below});
    const double q[] = {50, -179};
    const Match m = index.nearest(q);
    EXPECT_EQ(m.index, 0u);
    EXPECT_NEAR(m.distance, 2.0, 1e-12);
    const double unwrapped[] = {50, 181};  // the same direction
    EXPECT_EQ(index.nearest(unwrapped).index, 0u);
    EXPECT_NEAR(index.nearest(unwrapped).distance, 2.0, 1e-12);
  }
}

TEST(Retrieval, ScaleChangesTheNearest) {
  // Query (0, 0): point A is 10 cm off in rho, point B is 6 deg off in theta.
  const std::vector<double> points = {10, 0, 0, 6};
  const DimensionSpec equal[] = {{1, false}, {1, true}};
  const DimensionSpec theta_counts_double[] = {{1, false}, {0.5, true}};
  const double q[] = {0, 0};
  EXPECT_EQ(NearestNeighborIndex(points, equal).nearest(q).index, 1u);
  const Match m = NearestNeighborIndex(points, theta_counts_double).nearest(q);
  EXPECT_EQ(m.index, 0u);
  EXPECT_DOUBLE_EQ(m.distance, 10);
}

TEST(Retrieval, EmptyBadQueriesAndBadShapes) {
  const DimensionSpec dims[] = {{1, false}, {1, true}};
  const NearestNeighborIndex empty(std::span<const double>{}, dims);
  const double q[] = {1, 2};
  EXPECT_FALSE(empty.nearest(q).found());
  const std::vector<double> points(2000, 1.0);  // all equal: a single leaf
  const NearestNeighborIndex same(points, dims);
  EXPECT_TRUE(same.nearest(q).found());
  const double nan_q[] = {std::nan(""), 0};
  EXPECT_FALSE(same.nearest(nan_q).found());
  const double short_q[] = {1};
  EXPECT_FALSE(same.nearest(short_q).found());
  const std::vector<double> odd = {1, 2, 3};
  EXPECT_THROW(NearestNeighborIndex(odd, dims), std::invalid_argument);
  const DimensionSpec zero_scale[] = {{0, false}, {1, false}};
  EXPECT_THROW(NearestNeighborIndex(points, zero_scale), std::invalid_argument);
  const std::vector<double> inf_points = {1, std::numeric_limits<double>::infinity()};
  EXPECT_THROW(NearestNeighborIndex(inf_points, dims), std::invalid_argument);
}

TEST(Retrieval, AllocationCounterWorks) {
  const long before = tacit::testing::allocation_count();
  const auto p = std::make_unique<int>(1);
  EXPECT_EQ(tacit::testing::allocation_count() - before, 1);
}

TEST(Retrieval, QueriesDoNotAllocate) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-180, 180);
  std::vector<double> points(3 * 5000);
  for (double& v : points) v = u(rng);
  const DimensionSpec dims[] = {{1, true}, {2, false}, {1, false}};
  const NearestNeighborIndex index(points, dims);
  std::vector<double> queries(3 * 1000);
  for (double& v : queries) v = u(rng);
  double sink = 0;
  const long before = tacit::testing::allocation_count();
  for (std::size_t i = 0; i < 1000; ++i) {
    const std::span<const double> q(queries.data() + 3 * i, 3);
    sink += index.nearest(q).distance + index.nearest_brute_force(q).distance;
  }
  EXPECT_EQ(tacit::testing::allocation_count() - before, 0);
  EXPECT_GT(sink, 0);
}

Sample sample(double rho, double theta, double forward, double turn) {
  return {InputVector{{rho, theta, 0, 0}, 2}, Output{forward, 0, turn, 0}};
}

TEST(LearntBehavior, RetrievesAndReusesTheNearestCase) {
  const CaseBase cb = build_case_base(
      Behavior::kGetObject,
      std::vector{sample(0, 0, 0, 0),  // null: filtered out (id 1)
                  sample(100, 0, 1, 0), sample(50, 90, 0.2, 0.8), sample(50, -170, 0.1, -1)},
      {});
  const LearntBehavior behavior(cb);
  EXPECT_EQ(behavior.behavior(), Behavior::kGetObject);
  // Ball 1 m ahead of a robot facing +x: case 2.
  Decision d = behavior.decide(Situation{.robot = {0, 0, 0}, .object1 = {1.02, 0}});
  ASSERT_TRUE(d.valid());
  EXPECT_EQ(d.case_id, 2u);
  EXPECT_NEAR(d.distance, 2.0, 1e-9);
  EXPECT_EQ(d.output, (Output{1, 0, 0, 0}));
  EXPECT_NEAR(d.inputs[0], 102, 1e-9);
  // Ball half a metre behind, slightly to the left (bearing +175 deg): across the seam
  // from -170 (15 deg away), not 85 deg from +90.
  const double b = units::deg_to_rad(175);
  d = behavior.decide(
      Situation{.robot = {0, 0, 0}, .object1 = {0.5 * std::cos(b), 0.5 * std::sin(b)}});
  EXPECT_EQ(d.case_id, 4u);
  EXPECT_NEAR(d.distance, 15.0, 1e-9);
  EXPECT_EQ(d.output.turn, -1);

  const double nan = std::nan("");
  d = behavior.decide(Situation{.robot = {nan, 0, 0}, .object1 = {1, 0}});
  EXPECT_FALSE(d.valid());
  EXPECT_EQ(d.output, Output{});
}

TEST(LearntBehavior, DecideDoesNotAllocate) {
  std::vector<Sample> samples;
  for (int i = 0; i < 200; ++i) samples.push_back(sample(i * 7 % 250, (i * 37) % 360 - 180, 1, 0));
  const LearntBehavior behavior(build_case_base(Behavior::kGetObject, samples, {}));
  const long before = tacit::testing::allocation_count();
  double sink = 0;
  for (int i = 0; i < 1000; ++i) {
    sink += behavior.decide(Situation{.robot = {0, 0, 0.01 * i}, .object1 = {1, 0.5}}).distance;
  }
  EXPECT_EQ(tacit::testing::allocation_count() - before, 0);
  EXPECT_GE(sink, 0);
}

TEST(LearntBehavior, RejectsAnEmptyCaseBase) {
  try {
    LearntBehavior behavior(CaseBase::for_behavior(Behavior::kDefendObject), "x.csv");
    FAIL();
  } catch (const CaseBaseError& e) {
    EXPECT_STREQ(e.what(), "x.csv: the case-base has no cases");
  }
}

TEST(LearntBehavior, LoadsAFile) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("tacit_learnt_" + std::to_string(::getpid()) + ".csv"))
                               .string();
  write_case_base(
      path, build_case_base(
                Behavior::kGoSideline,
                std::vector{Sample{InputVector{{10, 20, 0, 0}, 2}, Output{0.5, 0.5, 0, 0}}}, {}));
  const LearntBehavior behavior = LearntBehavior::load(path);
  std::filesystem::remove(path);
  EXPECT_EQ(behavior.behavior(), Behavior::kGoSideline);
  EXPECT_EQ(behavior.decide(InputVector{{0, 0, 0, 0}, 2}).case_id, 1u);
}

}  // namespace
}  // namespace tacit::cbr
