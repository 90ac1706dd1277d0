// Filtering and the paper's greedy in-order Chebyshev clustering, on hand-worked examples.
// get_object inputs are (O_rho cm, O_theta deg); thresholds are the paper's (5, 0.25).

#include <gtest/gtest.h>

#include "tacit/cbr/builder.hpp"

namespace tacit::cbr {
namespace {

Sample sample(double rho, double theta, double forward, double turn = 0, int action = 0) {
  return {InputVector{{rho, theta, 0, 0}, 2}, Output{forward, 0, turn, action}};
}

std::vector<std::uint64_t> ids(const CaseBase& cb) {
  std::vector<std::uint64_t> out;
  for (const Case& c : cb.cases) out.push_back(c.id);
  return out;
}

using Ids = std::vector<std::uint64_t>;

CaseBase build(const std::vector<Sample>& samples) {
  return build_case_base(Behavior::kGetObject, samples, {});
}

TEST(NullFilter, AllAxesBelowEpsilonAndNoAction) {
  const double eps = Thresholds{}.null_epsilon;
  EXPECT_EQ(eps, 0.05);
  EXPECT_TRUE(is_null_output({0, 0, 0, 0}, eps));
  EXPECT_TRUE(is_null_output({0.049, -0.049, 0.049, 0}, eps));
  EXPECT_FALSE(is_null_output({0.05, 0, 0, 0}, eps));  // strict: |x| < eps is null
  EXPECT_FALSE(is_null_output({0, -0.05, 0, 0}, eps));
  EXPECT_FALSE(is_null_output({0, 0, 0.3, 0}, eps));
  EXPECT_FALSE(is_null_output({0, 0, 0, 1}, eps));  // a kick is not a null output
}

TEST(NullFilter, DropsNullCasesAndCountsStages) {
  const CaseBase cb = build(
      {sample(10, 0, 0.0), sample(50, 0, 0.5), sample(90, 0, 0.01, 0.02), sample(130, 0, 0, 0, 2)});
  EXPECT_EQ(cb.counts.raw, 4u);
  EXPECT_EQ(cb.counts.filtered, 2u);
  EXPECT_EQ(cb.counts.clustered, 2u);
  EXPECT_EQ(cb.counts.conflicts, 0u);
  EXPECT_EQ(ids(cb), (Ids{2, 4}));  // ids are positions in the raw samples
}

// A at 0, B at 4, C at 8 cm (same output). In order A, B, C: A removes B (4 < 5) but not
// C (8); C survives as its own case. In order B, A, C: B removes both (4 and 4).
TEST(Clustering, OrderMatters) {
  const CaseBase abc = build({sample(100, 0, 0.8), sample(104, 0, 0.8), sample(108, 0, 0.8)});
  EXPECT_EQ(ids(abc), (Ids{1, 3}));
  EXPECT_EQ(abc.cases[1].inputs[0], 108);

  const CaseBase bac = build({sample(104, 0, 0.8), sample(100, 0, 0.8), sample(108, 0, 0.8)});
  EXPECT_EQ(ids(bac), (Ids{1}));
  EXPECT_EQ(bac.cases[0].inputs[0], 104);
  EXPECT_EQ(bac.counts.clustered, 1u);
}

// The paper removes cases whose distance is "lower than" the threshold: strict <. Values
// chosen to be exact in binary floating point.
TEST(Clustering, InputThresholdIsStrict) {
  EXPECT_EQ(ids(build({sample(100, 0, 0.5), sample(105, 0, 0.5)})), (Ids{1, 2}));  // == 5
  EXPECT_EQ(ids(build({sample(100, 0, 0.5), sample(104.75, 0, 0.5)})), (Ids{1}));
  // Chebyshev: the largest component decides (rho 1 apart, theta 5 apart: not similar).
  EXPECT_EQ(ids(build({sample(100, 10, 0.5), sample(101, 15, 0.5)})), (Ids{1, 2}));
  EXPECT_EQ(ids(build({sample(100, 10, 0.5), sample(104.5, 14.5, 0.5)})), (Ids{1}));
}

TEST(Clustering, OutputThresholdIsStrictAndAboveItIsAConflict) {
  // Similar input, outputs exactly 0.25 apart: not similar -> kept and marked.
  // Both sides are marked, each listing the other: the first case of a group is no more
  // right than the later one.
  CaseBase cb = build({sample(100, 0, 0.5), sample(101, 0, 0.75)});
  ASSERT_EQ(ids(cb), (Ids{1, 2}));
  EXPECT_EQ(cb.cases[0].review, ReviewFlag::kConflictUnreviewed);
  EXPECT_EQ(cb.cases[0].conflicts_with, (Ids{2}));
  EXPECT_EQ(cb.cases[1].review, ReviewFlag::kConflictUnreviewed);
  EXPECT_EQ(cb.cases[1].conflicts_with, (Ids{1}));
  EXPECT_EQ(cb.counts.conflicts, 2u);
  // 0.125 apart: similar -> removed.
  cb = build({sample(100, 0, 0.5), sample(101, 0, 0.625)});
  EXPECT_EQ(ids(cb), (Ids{1}));
  EXPECT_EQ(cb.counts.conflicts, 0u);
  // Outputs are compared on every axis: turn differs.
  cb = build({sample(100, 0, 0.5, -0.5), sample(101, 0, 0.5, 0.5)});
  EXPECT_EQ(cb.count(ReviewFlag::kConflictUnreviewed), 2u);
}

TEST(Clustering, DifferentActionIsADifferentOutput) {
  EXPECT_EQ(output_distance({0.5, 0, 0, 0}, {0.5, 0, 0, 1}), kActionMismatchDistance);
  const CaseBase cb = build({sample(20, 0, 0.5, 0, 0), sample(20, 0, 0.5, 0, 1)});
  ASSERT_EQ(cb.cases.size(), 2u);
  EXPECT_EQ(cb.cases[0].review, ReviewFlag::kConflictUnreviewed);
  EXPECT_EQ(cb.cases[1].review, ReviewFlag::kConflictUnreviewed);
}

// Far apart inputs never interact, whatever their outputs.
TEST(Clustering, DissimilarInputIsNeverAConflict) {
  const CaseBase cb = build({sample(100, 0, 1), sample(110, 0, -1)});
  EXPECT_EQ(cb.count(ReviewFlag::kOk), 2u);
}

// A conflict stays in the case-base and becomes a C0 itself:
//   A (100, f=1), B (103, f=-1), C (106, f=-1)
//   C0 = A: B is 3 away, output differs -> A and B conflict; C is 6 away -> untouched.
//   C0 = B: C is 3 away, same output -> removed.
TEST(Clustering, AConflictIsAlsoARepresentative) {
  const CaseBase cb = build({sample(100, 0, 1), sample(103, 0, -1), sample(106, 0, -1)});
  ASSERT_EQ(ids(cb), (Ids{1, 2}));
  EXPECT_EQ(cb.cases[0].conflicts_with, (Ids{2}));
  EXPECT_EQ(cb.cases[1].conflicts_with, (Ids{1}));
  EXPECT_EQ(cb.counts.clustered, 2u);
  EXPECT_EQ(cb.counts.conflicts, 2u);
}

// A case similar in input to two earlier representatives with other outputs lists both.
//   A (100, f=1), B (106, f=0.5), C (103, f=-1): A and B are 6 apart (both stay);
//   C is 3 from each with a different output.
TEST(Clustering, ConflictListsEveryRepresentative) {
  const CaseBase cb = build({sample(100, 0, 1), sample(106, 0, 0.5), sample(103, 0, -1)});
  ASSERT_EQ(ids(cb), (Ids{1, 2, 3}));
  EXPECT_EQ(cb.cases[0].conflicts_with, (Ids{3}));
  EXPECT_EQ(cb.cases[1].conflicts_with, (Ids{3}));
  EXPECT_EQ(cb.cases[2].conflicts_with, (Ids{1, 2}));
}

// A case's list holds the earlier cases it clashes with, then the later ones, ascending:
//   A (100, f=1), B (103, f=-1), C (106, f=0.5), D (104, f=0.2)
//   C0 = A: B conflict (3), C untouched (6), D conflict (4, outputs 0.8 apart).
//   C0 = B: C conflict (3, 1.5 apart), D conflict (1, 1.2 apart).
//   C0 = C: D conflict (2, 0.3 apart). C0 = D: nothing after it.
TEST(Clustering, ListsHoldEarlierThenLaterPartners) {
  const CaseBase cb =
      build({sample(100, 0, 1), sample(103, 0, -1), sample(106, 0, 0.5), sample(104, 0, 0.2)});
  ASSERT_EQ(ids(cb), (Ids{1, 2, 3, 4}));
  EXPECT_EQ(cb.cases[0].conflicts_with, (Ids{2, 4}));
  EXPECT_EQ(cb.cases[1].conflicts_with, (Ids{1, 3, 4}));
  EXPECT_EQ(cb.cases[2].conflicts_with, (Ids{2, 4}));
  EXPECT_EQ(cb.cases[3].conflicts_with, (Ids{1, 2, 3}));
  EXPECT_EQ(cb.counts.conflicts, 4u);
}

// A conflict that a later representative removes leaves no mark on the case it clashed
// with:
//   A (100, f=1), D (106, f=-1), B (103, f=-1)
//   C0 = A: D is 6 away -> untouched; B is 3 away, output differs -> conflict with A.
//   C0 = D: B is 3 away, same output -> removed. A's only rival is gone: A is no conflict,
//   and D (6 from A) never was.
TEST(Clustering, ARemovedConflictLeavesNoMark) {
  const CaseBase cb = build({sample(100, 0, 1), sample(106, 0, -1), sample(103, 0, -1)});
  ASSERT_EQ(ids(cb), (Ids{1, 2}));
  EXPECT_EQ(cb.count(ReviewFlag::kOk), 2u);
  EXPECT_TRUE(cb.cases[0].conflicts_with.empty());
  EXPECT_EQ(cb.counts.conflicts, 0u);
}

// A case marked as a conflict by one representative can still be removed by a later one
// whose output it shares:
//   A (100, f=1), B (104, f=-1), C (107, f=-1)
//   C0 = A: B conflict (4 away), C untouched (7). C0 = B: C removed (3 away, same output).
// Reordered B, A, C: C0 = B: A conflict, C removed. Result B, A(conflict).
TEST(Clustering, HandWorkedSequenceBothOrders) {
  CaseBase cb = build({sample(100, 0, 1), sample(104, 0, -1), sample(107, 0, -1)});
  ASSERT_EQ(ids(cb), (Ids{1, 2}));
  EXPECT_EQ(cb.cases[0].conflicts_with, (Ids{2}));
  EXPECT_EQ(cb.cases[1].conflicts_with, (Ids{1}));

  cb = build({sample(104, 0, -1), sample(100, 0, 1), sample(107, 0, -1)});
  ASSERT_EQ(ids(cb), (Ids{1, 2}));
  EXPECT_EQ(cb.cases[0].inputs[0], 104);
  EXPECT_EQ(cb.cases[1].inputs[0], 100);
  EXPECT_EQ(cb.cases[0].conflicts_with, (Ids{2}));
  EXPECT_EQ(cb.cases[1].review, ReviewFlag::kConflictUnreviewed);

  // A later duplicate of the conflict's output near A: A (100, f=1), B (102, f=-1),
  // C (104, f=-1). C0 = A: B and C both conflicts. C0 = B: C removed, so A lists B only.
  cb = build({sample(100, 0, 1), sample(102, 0, -1), sample(104, 0, -1)});
  ASSERT_EQ(ids(cb), (Ids{1, 2}));
  EXPECT_EQ(cb.cases[0].conflicts_with, (Ids{2}));
  EXPECT_EQ(cb.counts.conflicts, 2u);
}

TEST(Clustering, AnglesWrapInDistances) {
  const std::vector<InputColumn> cols = CaseBase::for_behavior(Behavior::kGetObject).inputs;
  const InputVector a{{50, 350 - 360, 0, 0}, 2}, b{{50, 10, 0, 0}, 2};
  EXPECT_DOUBLE_EQ(input_distance(a, b, cols), 20);
  const InputVector c{{50, 178, 0, 0}, 2}, d{{50, -178, 0, 0}, 2};
  EXPECT_DOUBLE_EQ(input_distance(c, d, cols), 4);
  // 178 and -178 deg are 4 apart: the second is removed.
  EXPECT_EQ(ids(build({sample(50, 178, 0.5), sample(50, -178, 0.5)})), (Ids{1}));
  // Unwrapped input (e.g. 350) is wrapped on the way in.
  const CaseBase cb = build({sample(50, 350, 0.5)});
  EXPECT_DOUBLE_EQ(cb.cases[0].inputs[1], -10);
  // A linear input does not wrap: R_Y 178 and -178 cm are far apart.
  const std::vector<InputColumn> side = CaseBase::for_behavior(Behavior::kGoSideline).inputs;
  const InputVector e{{0, 178, 0, 0}, 2}, f{{0, -178, 0, 0}, 2};
  EXPECT_DOUBLE_EQ(input_distance(e, f, side), 356);
}

TEST(Clustering, SampleIdsBecomeCaseIds) {
  std::vector<Sample> s = {sample(100, 0, 1), sample(100, 0, 0), sample(150, 0, 1)};
  s[0].id = 7;
  s[1].id = 9;
  s[2].id = 30;
  EXPECT_EQ(ids(build(s)), (Ids{7, 30}));
  s[2].id = 9;
  EXPECT_THROW(build(s), std::invalid_argument);
}

TEST(Clustering, CustomThresholdsAndScales) {
  BuildOptions opt;
  opt.thresholds.input = 10;
  opt.scales = {2, 0.5};
  const CaseBase cb =
      build_case_base(Behavior::kGetObject, std::vector{sample(100, 0, 1), sample(108, 0, 1)}, opt);
  EXPECT_EQ(ids(cb), (Ids{1}));
  EXPECT_EQ(cb.inputs[0].scale, 2);
  EXPECT_EQ(cb.inputs[1].scale, 0.5);
  EXPECT_EQ(cb.thresholds.input, 10);
}

TEST(Stats, InputRanges) {
  const CaseBase cb = build({sample(100, -30, 1), sample(20, 45, 1), sample(60, 0, -1)});
  const auto r = input_ranges(cb);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].min, 20);
  EXPECT_EQ(r[0].max, 100);
  EXPECT_EQ(r[1].min, -30);
  EXPECT_EQ(r[1].max, 45);
}

}  // namespace
}  // namespace tacit::cbr
