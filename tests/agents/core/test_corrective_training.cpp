// Corrective training (DAgger): what a robot in training mode executes, and its config key.

#include <gtest/gtest.h>

#include "tacit/agent/agent_core.hpp"
#include "tacit/config.hpp"

namespace tacit::agent {
namespace {

arbiter::Decision decision(double forward, double strafe, double turn,
                           arbiter::Action action = arbiter::Action::kNone) {
  arbiter::Decision d;
  d.forward = forward;
  d.strafe = strafe;
  d.turn = turn;
  d.action = action;
  return d;
}

TEST(CorrectiveTraining, WithoutItTheTrainerAlwaysDrives) {
  const auto c = choose_training_command(decision(0.5, 0, 0), decision(0.5, 0, 0), std::nullopt);
  EXPECT_TRUE(c.trainer_drives);
  const auto far = choose_training_command(decision(1, 1, 1), decision(-1, 0, 0), std::nullopt);
  EXPECT_TRUE(far.trainer_drives);
  EXPECT_EQ(far.executed.forward, -1);
  EXPECT_EQ(far.executed.strafe, 0);
}

TEST(CorrectiveTraining, OwnCommandDrivesWhileTheTrainerAgrees) {
  const CorrectiveTraining ct{.takeover = 0.3};
  const auto c = choose_training_command(decision(0.8, -0.2, 0.1), decision(0.6, 0, 0.35), ct);
  EXPECT_FALSE(c.trainer_drives);
  EXPECT_DOUBLE_EQ(c.executed.forward, 0.8);
  EXPECT_DOUBLE_EQ(c.executed.strafe, -0.2);
  EXPECT_DOUBLE_EQ(c.executed.turn, 0.1);
}

TEST(CorrectiveTraining, TrainerTakesOverWhenOneAxisDiffersByMoreThanTheThreshold) {
  const CorrectiveTraining ct{.takeover = 0.3};
  // Only the turn differs, by 0.5.
  const auto c = choose_training_command(decision(0.5, 0, -0.2), decision(0.5, 0, 0.3), ct);
  EXPECT_TRUE(c.trainer_drives);
  EXPECT_DOUBLE_EQ(c.executed.turn, 0.3);
  // Exactly at the threshold the robot keeps driving.
  const auto at = choose_training_command(decision(0.5, 0, 0), decision(0.5, 0.25, 0),
                                          CorrectiveTraining{.takeover = 0.25});
  EXPECT_FALSE(at.trainer_drives);
}

TEST(CorrectiveTraining, ADifferentActionIsAlwaysATakeover) {
  const CorrectiveTraining ct{.takeover = 2.0};
  const auto c =
      choose_training_command(decision(0, 0, 0), decision(0, 0, 0, arbiter::Action::kKick), ct);
  EXPECT_TRUE(c.trainer_drives);
  EXPECT_EQ(c.executed.action, arbiter::Action::kKick);
}

TEST(CorrectiveTraining, ZeroThresholdMeansTheTrainerDrivesOnAnyDifference) {
  const CorrectiveTraining ct{.takeover = 0};
  EXPECT_FALSE(
      choose_training_command(decision(0.1, 0, 0), decision(0.1, 0, 0), ct).trainer_drives);
  EXPECT_TRUE(
      choose_training_command(decision(0.1, 0, 0), decision(0.11, 0, 0), ct).trainer_drives);
}

TEST(CorrectiveTraining, ConfigKey) {
  const auto c = AgentConfig::from_config(ConfigNode::from_string(
      "controller: stopped\ncorrective_training: {takeover: 0.4}\n", "t.yaml"));
  ASSERT_TRUE(c.corrective.has_value());
  EXPECT_DOUBLE_EQ(c.corrective->takeover, 0.4);
  const auto d = AgentConfig::from_config(
      ConfigNode::from_string("controller: stopped\ncorrective_training: {}\n", "t.yaml"));
  ASSERT_TRUE(d.corrective.has_value());
  EXPECT_DOUBLE_EQ(d.corrective->takeover, 0.3);
  const auto none =
      AgentConfig::from_config(ConfigNode::from_string("controller: stopped\n", "t.yaml"));
  EXPECT_FALSE(none.corrective.has_value());
}

TEST(CorrectiveTraining, ConfigRejectsBadValues) {
  for (const char* bad :
       {"corrective_training: {takeover: -0.1}\n", "corrective_training: {takeover: 2.5}\n",
        "corrective_training: {threshold: 0.3}\n"}) {
    EXPECT_THROW(AgentConfig::from_config(
                     ConfigNode::from_string(std::string("controller: stopped\n") + bad, "t.yaml")),
                 ConfigError)
        << bad;
  }
}

}  // namespace
}  // namespace tacit::agent
