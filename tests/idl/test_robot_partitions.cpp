// team/pose and agent/status are shared topics keyed by robot: a writer speaks for the robot
// whose partition it publishes in, and readers take a sample only when its robot_id is that
// partition (what DDS Security permissions can then restrict). No security needed here.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "../integration/domain.hpp"
#include "tacit/contract/dds.hpp"

namespace tacit::contract {
namespace {

// A domain no other test or eval on this machine holds meanwhile (a domain from the pid alone
// met an eval's team/pose samples under load); the same one for every test in this process.
int test_domain() {
  static const int domain = tacit::testing::claim_domain();
  return domain;
}

struct Received {
  std::vector<std::string> robots;
  std::uint64_t rejected = 0;
};

// Writes `samples` through `writer` for a while; returns what `reader` took.
Received exchange(Writer<msg::PoseEstimate>& writer, Reader<msg::PoseEstimate>& reader,
                  const std::vector<msg::PoseEstimate>& samples) {
  Received out;
  DataWaiter waiter;
  waiter.attach(reader);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (std::chrono::steady_clock::now() < deadline) {
    for (const auto& s : samples) writer.write(s);
    waiter.wait(std::chrono::milliseconds(20));
    reader.take([&](const msg::PoseEstimate& p) { out.robots.push_back(p.robot_id()); });
    if (!out.robots.empty() && reader.rejected() > 0) break;
  }
  out.rejected = reader.rejected();
  return out;
}

msg::PoseEstimate pose_of(const std::string& robot) {
  msg::PoseEstimate p;
  p.robot_id(robot);
  p.team(msg::TEAM_BLUE);
  return p;
}

TEST(RobotPartitions, AWriterSpeaksOnlyForTheRobotOfItsPartition) {
  Participant a({.name = "test_a", .domain_id = test_domain()});
  Participant b({.name = "test_b", .domain_id = test_domain()});
  auto writer = a.writer(topics::kTeamPose, "r1");
  auto reader = b.reader(topics::kTeamPose);
  const Received got = exchange(writer, *reader, {pose_of("r1"), pose_of("r2")});
  ASSERT_FALSE(got.robots.empty()) << "nothing arrived";
  for (const auto& r : got.robots) EXPECT_EQ(r, "r1") << "r1's writer spoke for " << r;
  EXPECT_GT(got.rejected, 0u) << "the r2 samples were not counted";
}

TEST(RobotPartitions, AWriterInNoPartitionSpeaksForNoRobot) {
  Participant a({.name = "test_a", .domain_id = test_domain()});
  Participant b({.name = "test_b", .domain_id = test_domain()});
  auto writer = a.writer(topics::kTeamPose);
  auto reader = b.reader(topics::kTeamPose);
  const Received got = exchange(writer, *reader, {pose_of("r1")});
  EXPECT_TRUE(got.robots.empty());
  EXPECT_GT(got.rejected, 0u) << "the writer was not even matched";
}

TEST(RobotPartitions, OwnWritersAreKnownToTheSameParticipant) {
  Participant a({.name = "test_a", .domain_id = test_domain()});
  auto writer = a.writer(topics::kTeamPose, "r3");
  auto reader = a.reader(topics::kTeamPose);
  const Received got = exchange(writer, *reader, {pose_of("r3")});
  ASSERT_FALSE(got.robots.empty());
  EXPECT_EQ(got.rejected, 0u);
}

}  // namespace
}  // namespace tacit::contract
