// The DDS Security policy derived from the topic table: each identity may write exactly
// what its role needs, and a robot-bound identity nothing of another robot's.

#include <gtest/gtest.h>

#include <algorithm>

#include "tacit/contract/access.hpp"
#include "tacit/contract/topics.hpp"

namespace tacit::contract {
namespace {

using Perms = std::vector<TopicPermission>;

Perms sorted(Perms p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.topic != b.topic ? a.topic < b.topic : a.partition < b.partition;
  });
  return p;
}

TEST(Access, AnAgentWritesOnlyItsOwnRobotsCommandPoseStatusParticlesAndTrainingSamples) {
  const Grant g = grant_for({Role::kAgent, "r1"});
  EXPECT_EQ(sorted(g.publish), sorted({{topic_name(topics::kCommand, "r1"), ""},
                                       {topic_name(topics::kTrainingSample, "r1"), ""},
                                       {std::string(topics::kTeamPose.pattern), "r1"},
                                       {std::string(topics::kAgentStatus.pattern), "r1"},
                                       {std::string(topics::kParticles.pattern), "r1"}}));
  // It reads its own sensing and teleop, the team's poses and statuses (any robot's
  // partition), the game.
  EXPECT_EQ(sorted(g.subscribe), sorted({{topic_name(topics::kSensing, "r1"), ""},
                                         {topic_name(topics::kTeleop, "r1"), ""},
                                         {std::string(topics::kTeamPose.pattern), "*"},
                                         {std::string(topics::kAgentStatus.pattern), "*"},
                                         {std::string(topics::kGameState.pattern), ""}}));
}

TEST(Access, ATeleopWritesOnlyItsOwnRobotsTeleopTopic) {
  const Grant g = grant_for({Role::kTeleop, "r2"});
  EXPECT_EQ(g.publish, (Perms{{topic_name(topics::kTeleop, "r2"), ""}}));
  for (const auto& p : g.subscribe) {
    EXPECT_EQ(p.topic.find("r1"), std::string::npos) << p.topic;
    EXPECT_EQ(p.topic.find('*'), std::string::npos) << p.topic;
  }
}

TEST(Access, TheSimWritesSensingTruthAndGameStateAndReadsEveryCommand) {
  const Grant g = grant_for({Role::kSim, {}});
  EXPECT_EQ(sorted(g.publish), sorted({{topic_name(topics::kSensing, "*"), ""},
                                       {std::string(topics::kSimTruth.pattern), ""},
                                       {std::string(topics::kGameState.pattern), ""}}));
  const auto reads = [&](const TopicPermission& p) {
    return std::find(g.subscribe.begin(), g.subscribe.end(), p) != g.subscribe.end();
  };
  EXPECT_TRUE(reads({topic_name(topics::kCommand, "*"), ""}));
  EXPECT_TRUE(reads({std::string(topics::kSimControl.pattern), ""}));
}

TEST(Access, ViewerWritesNothingAndEvalOnlyControlsTheSim) {
  EXPECT_TRUE(grant_for({Role::kViewer, {}}).publish.empty());
  EXPECT_EQ(grant_for({Role::kEval, {}}).publish,
            (Perms{{std::string(topics::kSimControl.pattern), ""}}));
}

TEST(Access, NoRobotBoundIdentityMayWriteForAnotherRobot) {
  for (const auto& id : team_identities({"r1", "r2", "r3"})) {
    if (id.robot.empty()) continue;
    for (const auto& p : grant_for(id).publish) {
      EXPECT_EQ(p.topic.find('*'), std::string::npos) << id.name() << " " << p.topic;
      for (const std::string other : {"r1", "r2", "r3"}) {
        if (other == id.robot) continue;
        EXPECT_EQ(p.topic.find(other), std::string::npos) << id.name() << " " << p.topic;
        EXPECT_NE(p.partition, other) << id.name() << " " << p.topic;
      }
    }
  }
}

TEST(Access, IdentityNamesRoundTripAndBadOnesAreRefused) {
  const auto ids = team_identities({"r1", "r10"});
  ASSERT_EQ(ids.size(), 7u);
  for (const auto& id : ids) {
    const auto back = parse_identity(id.name());
    ASSERT_TRUE(back) << id.name();
    EXPECT_EQ(back->name(), id.name());
  }
  EXPECT_EQ(parse_identity("agent_r10")->robot, "r10");
  for (const char* bad : {"", "agent", "agent_", "agent_R1", "teleop_r1/x", "sim_r1", "robot"}) {
    EXPECT_FALSE(parse_identity(bad)) << bad;
  }
  EXPECT_EQ(subject_name({Role::kAgent, "r1"}), "CN=agent_r1,O=Tacit");
  EXPECT_EQ(openssl_subject({Role::kAgent, "r1"}), "/O=Tacit/CN=agent_r1");
}

TEST(Access, PermissionsDocumentHoldsOnePartitionPerRuleAndDeniesTheRest) {
  const std::string xml = permissions_xml(grant_for({Role::kAgent, "r1"}), "2026-01-01T00:00:00",
                                          "2036-01-01T00:00:00");
  EXPECT_NE(xml.find("<subject_name>CN=agent_r1,O=Tacit</subject_name>"), std::string::npos);
  EXPECT_NE(xml.find("<not_before>2026-01-01T00:00:00</not_before>"), std::string::npos);
  EXPECT_NE(xml.find("<default>DENY</default>"), std::string::npos);
  // Three partitions ("" for per-robot topics, r1 for writing, * for reading): three rules.
  std::size_t rules = 0;
  for (auto at = xml.find("<allow_rule>"); at != std::string::npos;
       at = xml.find("<allow_rule>", at + 1)) {
    ++rules;
  }
  EXPECT_EQ(rules, 3u) << xml;
  EXPECT_NE(xml.find("<partition>r1</partition>"), std::string::npos);
  EXPECT_TRUE(valid_permissions_date("2026-12-14T23:59:00"));
  EXPECT_FALSE(valid_permissions_date("2026-12-14 23:59:00"));
  EXPECT_FALSE(valid_permissions_date("2026-12-14T23:59"));
}

TEST(Access, GovernanceRefusesStrangersAndProtectsEveryTopic) {
  const std::string xml = governance_xml();
  for (const char* needle :
       {"<allow_unauthenticated_participants>false</allow_unauthenticated_participants>",
        "<enable_join_access_control>true</enable_join_access_control>",
        "<discovery_protection_kind>ENCRYPT</discovery_protection_kind>",
        "<liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>",
        "<topic_expression>*</topic_expression>",
        "<enable_write_access_control>true</enable_write_access_control>",
        "<enable_read_access_control>true</enable_read_access_control>",
        "<data_protection_kind>ENCRYPT</data_protection_kind>"}) {
    EXPECT_NE(xml.find(needle), std::string::npos) << needle;
  }
}

}  // namespace
}  // namespace tacit::contract
