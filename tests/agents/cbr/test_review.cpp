// Supervised verification: keep or drop each conflict, by policy or interactively.

#include <gtest/gtest.h>

#include <sstream>

#include "tacit/cbr/builder.hpp"
#include "tacit/cbr/review.hpp"

namespace tacit::cbr {
namespace {

using Ids = std::vector<std::uint64_t>;

Sample sample(double rho, double forward) {
  return {InputVector{{rho, 0, 0, 0}, 2}, Output{forward, 0, 0, 0}};
}

// Hand-worked (the builder marks both sides of each conflict):
//   1: rho 100 f=1     conflict with 2
//   2: rho 103 f=-1    conflict with 1 and 3
//   3: rho 107 f=0.5   conflict with 2 only (7 from case 1)
//   4: rho 200 f=1     conflict with 5
//   5: rho 202 f=-1    conflict with 4
CaseBase conflicted() {
  CaseBase cb = build_case_base(Behavior::kGetObject,
                                std::vector{sample(100, 1), sample(103, -1), sample(107, 0.5),
                                            sample(200, 1), sample(202, -1)},
                                {});
  EXPECT_EQ(cb.cases.size(), 5u);
  EXPECT_EQ(cb.cases[0].conflicts_with, (Ids{2}));
  EXPECT_EQ(cb.cases[1].conflicts_with, (Ids{1, 3}));
  EXPECT_EQ(cb.cases[2].conflicts_with, (Ids{2}));
  EXPECT_EQ(cb.cases[3].conflicts_with, (Ids{5}));
  EXPECT_EQ(cb.cases[4].conflicts_with, (Ids{4}));
  return cb;
}

Ids ids(const CaseBase& cb) {
  Ids out;
  for (const Case& c : cb.cases) out.push_back(c.id);
  return out;
}

TEST(ReviewPolicy, Parse) {
  EXPECT_EQ(parse_review_policy("keep-all"), ReviewPolicy::kKeepAll);
  EXPECT_EQ(parse_review_policy("drop-all"), ReviewPolicy::kDropAll);
  EXPECT_EQ(parse_review_policy("keep-first"), ReviewPolicy::kKeepFirst);
  EXPECT_FALSE(parse_review_policy("keep").has_value());
}

TEST(ReviewPolicy, KeepAll) {
  CaseBase cb = conflicted();
  const ReviewSummary s = apply_review_policy(cb, ReviewPolicy::kKeepAll);
  EXPECT_EQ(s.kept, 5u);
  EXPECT_EQ(s.dropped, 0u);
  EXPECT_EQ(ids(cb), (Ids{1, 2, 3, 4, 5}));
  EXPECT_EQ(cb.count(ReviewFlag::kConflictKept), 5u);
  EXPECT_EQ(cb.count(ReviewFlag::kConflictUnreviewed), 0u);
  EXPECT_EQ(cb.reviewed_kept, 5u);
  // A second review finds nothing left to decide.
  EXPECT_EQ(apply_review_policy(cb, ReviewPolicy::kDropAll).dropped, 0u);
}

TEST(ReviewPolicy, DropAll) {
  CaseBase cb = conflicted();
  const ReviewSummary s = apply_review_policy(cb, ReviewPolicy::kDropAll);
  EXPECT_EQ(s.dropped, 5u);  // both sides of every conflict
  EXPECT_TRUE(cb.cases.empty());
  EXPECT_EQ(cb.reviewed_dropped, 5u);
  EXPECT_EQ(cb.counts.conflicts, 5u);  // the build's tally is history, not the current state
}

// Case 1 has no rival kept before it and stays; case 2 loses to case 1; with 2 gone, case 3
// has no remaining rival and stays; case 4 stays and case 5 loses to it.
TEST(ReviewPolicy, KeepFirst) {
  CaseBase cb = conflicted();
  const ReviewSummary s = apply_review_policy(cb, ReviewPolicy::kKeepFirst);
  EXPECT_EQ(s.kept, 3u);
  EXPECT_EQ(s.dropped, 2u);
  EXPECT_EQ(ids(cb), (Ids{1, 3, 4}));
  EXPECT_EQ(cb.count(ReviewFlag::kConflictKept), 3u);
}

TEST(ReviewInteractive, AsksAboutEachConflict) {
  CaseBase cb = conflicted();
  // drop 1, keep 2 (after a re-ask), skip 3, keep 4, drop 5: a person can drop the first
  // case of a group and keep the later one.
  std::istringstream in("d\nwhat\nk\ns\nk\nd\n");
  std::ostringstream out;
  const ReviewSummary s = review_interactive(cb, in, out);
  EXPECT_EQ(s.kept, 2u);
  EXPECT_EQ(s.dropped, 2u);
  EXPECT_EQ(s.undecided, 1u);
  EXPECT_EQ(ids(cb), (Ids{2, 3, 4}));
  EXPECT_EQ(cb.cases[0].review, ReviewFlag::kConflictKept);
  EXPECT_EQ(cb.cases[1].review, ReviewFlag::kConflictUnreviewed);
  const std::string text = out.str();
  EXPECT_NE(text.find("conflict 1 of 5"), std::string::npos) << text;
  EXPECT_NE(text.find("vs case 2: O_rho=103 cm"), std::string::npos) << text;
  EXPECT_NE(text.find("case 2: O_rho=103 cm, O_theta=0 deg -> forward=-1"), std::string::npos)
      << text;
  EXPECT_NE(text.find("vs case 1: O_rho=100 cm"), std::string::npos) << text;
  EXPECT_NE(text.find("please answer k, d, s or q"), std::string::npos) << text;
}

// What a person reads has at most 3 decimals (the file keeps every digit).
TEST(ReviewInteractive, ACaseReadsWithoutFloatingPointNoise) {
  CaseBase cb = conflicted();
  cb.cases[0].inputs[1] = -1.1899999999999977;
  cb.cases[0].output.turn = -0.0001;
  const std::string text = describe_case(cb, cb.cases[0]);
  EXPECT_NE(text.find("O_theta=-1.19 deg"), std::string::npos) << text;
  EXPECT_NE(text.find(" turn=0 "), std::string::npos) << text;
  EXPECT_EQ(display_number(58.52000000000001), "58.52");
  EXPECT_EQ(display_number(117.92), "117.92");
  EXPECT_EQ(display_number(0.814), "0.814");
  EXPECT_EQ(display_number(-0.0004), "0");
  EXPECT_EQ(display_number(1e6), "1000000");
}

TEST(ReviewInteractive, QuitAndEndOfInputKeepTheRestUnreviewed) {
  CaseBase cb = conflicted();
  std::istringstream quit("d\nq\n");
  std::ostringstream out;
  ReviewSummary s = review_interactive(cb, quit, out);
  EXPECT_EQ(s.dropped, 1u);
  EXPECT_EQ(s.undecided, 4u);
  EXPECT_EQ(ids(cb), (Ids{2, 3, 4, 5}));

  std::istringstream eof("");
  s = review_interactive(cb, eof, out);
  EXPECT_EQ(s.undecided, 4u);
  EXPECT_EQ(cb.count(ReviewFlag::kConflictUnreviewed), 4u);
  // Case 2's rival 1 was dropped: the prompt says so.
  std::istringstream keep("k\n");
  std::ostringstream out2;
  review_interactive(cb, keep, out2);
  EXPECT_NE(out2.str().find("vs case 1 (no longer in the case-base)"), std::string::npos)
      << out2.str();
}

}  // namespace
}  // namespace tacit::cbr
