// The scripted trainer on the belief acts, for the truth of tick k, on the robot's sample of
// tick k-1 exactly, whatever else has arrived (the defect: it took the newest sample, k-1 or
// k-2 or none by arrival order, and a seeded training run differed from run to run).

#include <gtest/gtest.h>

#include <string>

#include "tacit/teleop/belief_by_tick.hpp"

namespace {

using tacit::teleop::BeliefByTick;

TEST(BeliefByTick, TruthOfTickKUsesTheSampleOfTickKMinusOne) {
  BeliefByTick<std::string> b;
  b.add(3, 100, "s100");
  b.add(3, 101, "s101");
  ASSERT_NE(b.for_truth(3, 102), nullptr);
  EXPECT_EQ(*b.for_truth(3, 102), "s101");
  EXPECT_EQ(*b.for_truth(3, 101), "s100");
  EXPECT_EQ(b.for_truth(3, 103), nullptr);  // the sample of 102 has not come
}

TEST(BeliefByTick, WaitsForTheSampleOfTheTickBeforeNotTheNewestOne) {
  // Arrival order 1: the truth of 102 comes before the robot's sample of 101.
  BeliefByTick<std::string> late;
  late.add(3, 100, "s100");
  EXPECT_FALSE(late.ready(3, 102, /*trainer_has_commanded=*/true));
  late.add(3, 101, "s101");
  EXPECT_TRUE(late.ready(3, 102, true));
  // Arrival order 2: the sample of 101 first. Both give the same belief.
  BeliefByTick<std::string> early;
  early.add(3, 100, "s100");
  early.add(3, 101, "s101");
  EXPECT_TRUE(early.ready(3, 102, true));
  EXPECT_EQ(*late.for_truth(3, 102), *early.for_truth(3, 102));
}

TEST(BeliefByTick, AnEpisodesSecondTickWaitsForItsFirstTicksSample) {
  BeliefByTick<std::string> b;
  b.add(0, 250, "last of episode 0");
  // Episode 1 starts at tick 252; its first truth the trainer sees is of tick 253.
  EXPECT_FALSE(b.ready(1, 253, true));
  EXPECT_EQ(b.for_truth(1, 253), nullptr);  // nothing of the previous episode passes for it
  b.add(1, 252, "first of episode 1");
  EXPECT_TRUE(b.ready(1, 253, true));
  EXPECT_EQ(*b.for_truth(1, 253), "first of episode 1");
  EXPECT_EQ(b.for_truth(0, 251), nullptr);  // the old episode is dropped
}

TEST(BeliefByTick, BeforeTheTrainersFirstCommandThereIsNothingToWaitFor) {
  // The robot sends samples only in training mode, i.e. once it has a trainer's command.
  BeliefByTick<std::string> b;
  EXPECT_TRUE(b.ready(0, 11, /*trainer_has_commanded=*/false));
  EXPECT_EQ(b.for_truth(0, 11), nullptr);
  EXPECT_FALSE(b.ready(0, 12, true));
}

TEST(BeliefByTick, KeepsOnlyRecentTicks) {
  BeliefByTick<std::string> b;
  for (std::uint64_t t = 100; t < 200; ++t) b.add(2, t, std::to_string(t));
  EXPECT_EQ(*b.for_truth(2, 200), "199");
  EXPECT_EQ(b.for_truth(2, 150), nullptr);
}

}  // namespace
