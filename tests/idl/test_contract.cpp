// Every topic's sample makes the round trip through Fast DDS between two participants
// (localhost profile), and invalid samples are rejected and counted, never delivered.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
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

class ContractTest : public ::testing::Test {
 protected:
  ContractTest()
      : a_({.name = "test_a", .domain_id = test_domain()}),
        b_({.name = "test_b", .domain_id = test_domain()}) {}

  // Writes `sample` until the reader gets it (discovery takes a moment), returns it.
  template <typename Msg, typename PubSub>
  std::optional<Msg> round_trip(const Topic<Msg, PubSub>& topic, const Msg& sample,
                                std::string_view robot = "r1", std::uint64_t* rejected = nullptr) {
    auto writer = a_.writer(topic, robot);
    auto reader = b_.reader(topic, robot);
    DataWaiter waiter;
    waiter.attach(*reader);
    std::optional<Msg> got;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!got && std::chrono::steady_clock::now() < deadline) {
      writer.write(sample);
      waiter.wait(std::chrono::milliseconds(50));
      reader->take([&](const Msg& m) { got = m; });
      if (rejected && reader->rejected() > 0) break;
    }
    if (rejected) *rejected = reader->rejected();
    return got;
  }

  // Whether `sample` arrives, equal to what was sent.
  template <typename Msg, typename PubSub>
  ::testing::AssertionResult round_trips(const Topic<Msg, PubSub>& topic, const Msg& sample,
                                         std::string_view robot = "r1") {
    const std::string name = topic_name(topic, robot);
    const auto got = round_trip(topic, sample, robot);
    if (!got) return ::testing::AssertionFailure() << "nothing arrived on " << name;
    if (!(*got == sample)) {
      return ::testing::AssertionFailure() << "what arrived on " << name << " is not what was sent";
    }
    return ::testing::AssertionSuccess();
  }

  Participant a_;
  Participant b_;
};

TEST_F(ContractTest, TopicNamesArePerRobotWhereSecurityNeedsThem) {
  EXPECT_EQ(topic_name(topics::kSensing, "r1"), "robot/r1/sensing");
  EXPECT_EQ(topic_name(topics::kCommand, "r2"), "robot/r2/cmd");
  EXPECT_EQ(topic_name(topics::kTeleop, "r2"), "robot/r2/teleop");
  EXPECT_EQ(topic_name(topics::kTeamPose, "r2"), "team/pose");
  EXPECT_TRUE(valid_robot_id("r1"));
  EXPECT_FALSE(valid_robot_id("R1"));
  EXPECT_FALSE(valid_robot_id("r1/cmd"));
  EXPECT_FALSE(valid_robot_id(""));
  EXPECT_THROW(a_.writer(topics::kCommand, "../x"), DdsError);
}

TEST_F(ContractTest, SensingRoundTrips) {
  msg::RobotSensing s;
  s.robot_id("r1");
  s.tick(42);
  s.stamp(4.2);
  s.episode(3);
  s.episode_seed(99);
  s.odom().dx(0.01);
  s.odom().dtheta(-0.02);
  s.holding_ball(true);
  msg::LandmarkDetection l;
  l.landmark_id(5);
  l.bearing(0.3f);
  l.range(1.5f);
  s.landmarks().push_back(l);
  msg::ObjectDetection o;
  o.kind(msg::OBJECT_ROBOT);
  o.team(msg::TEAM_YELLOW);
  o.range(0.7f);
  s.objects().push_back(o);
  EXPECT_TRUE(round_trips(topics::kSensing, s));
}

// A camera frame (208 x 160 bgr8, about 100 kB) in the sensing sample arrives whole.
TEST_F(ContractTest, SensingWithACameraImageRoundTripsAndIsChecked) {
  msg::RobotSensing s;
  s.robot_id("r1");
  s.tick(7);
  s.image().width(208);
  s.image().height(160);
  s.image().encoding(msg::IMAGE_ENCODING_BGR8);
  s.image().data().resize(208 * 160 * 3);
  for (std::size_t i = 0; i < s.image().data().size(); ++i) {
    s.image().data()[i] = static_cast<std::uint8_t>(i * 31);
  }
  EXPECT_TRUE(is_valid(s));
  EXPECT_TRUE(round_trips(topics::kSensing, s));

  msg::RobotSensing bad = s;
  bad.image().data().pop_back();  // not width * height * 3
  EXPECT_FALSE(is_valid(bad));
  bad = s;
  bad.image().encoding("yuv422");
  EXPECT_FALSE(is_valid(bad));
  bad = s;
  bad.image().width(0);  // no image, but data
  EXPECT_FALSE(is_valid(bad));
}

// take_swappable hands over the sample itself (the agent swaps camera images out rather than
// copy them): what is swapped out is the image sent, and the junk swapped in, now the reader's
// scratch, does not leak into the next sample.
TEST_F(ContractTest, ImagesSwappedOutOfTheReaderAreTheImagesSent) {
  auto image = [](std::uint64_t tick) {
    msg::RobotSensing s;
    s.robot_id("r1");
    s.tick(tick);
    s.image().width(208);
    s.image().height(160);
    s.image().encoding(msg::IMAGE_ENCODING_BGR8);
    s.image().data().resize(208 * 160 * 3);
    for (std::size_t i = 0; i < s.image().data().size(); ++i) {
      s.image().data()[i] = static_cast<std::uint8_t>(i * 31 + tick);
    }
    return s;
  };
  auto writer = a_.writer(topics::kSensing, "r1");
  auto reader = b_.reader(topics::kSensing, "r1");
  DataWaiter waiter;
  waiter.attach(*reader);
  std::map<std::uint64_t, msg::RobotSensing> got;
  std::uint64_t tick = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (got.size() < 3 && std::chrono::steady_clock::now() < deadline) {
    writer.write(image(++tick));
    waiter.wait(std::chrono::milliseconds(50));
    reader->take_swappable([&](msg::RobotSensing& m) {
      msg::RobotSensing mine;
      mine.robot_id("junk");
      mine.image().data().assign(7, 1);
      std::swap(mine, m);
      got.emplace(mine.tick(), std::move(mine));
    });
  }
  ASSERT_EQ(got.size(), 3u);
  for (const auto& [t, s] : got) EXPECT_EQ(s, image(t)) << "tick " << t;
}

TEST_F(ContractTest, PoseCommandTeleopStatusRoundTrip) {
  msg::PoseEstimate p;
  p.robot_id("r2");
  p.team(msg::TEAM_BLUE);
  p.pose().x(0.5);
  p.pose().theta(-1.0);
  p.covariance()[0] = 0.01;
  p.ball_seen(true);
  p.ball_x(0.1);
  EXPECT_TRUE(round_trips(topics::kTeamPose, p, "r2"));

  msg::MotionCommand c;
  c.robot_id("r1");
  c.tick(7);
  c.forward(0.5f);
  c.turn(-1.0f);
  c.action(msg::ACTION_KICK);
  EXPECT_TRUE(round_trips(topics::kCommand, c));

  msg::TeleopCommand t;
  t.robot_id("r1");
  t.sequence_number(12);
  t.training(true);
  t.behavior("get_object");
  t.strafe(0.25f);
  EXPECT_TRUE(round_trips(topics::kTeleop, t));

  msg::AgentStatus st;
  st.robot_id("r1");
  st.mode("auto");
  msg::BehaviorActivation act;
  act.name("get_object");
  act.bound_object("ball");
  act.weight(1.0f);
  act.case_id(17);
  act.case_distance(3.5f);
  st.behaviors().push_back(act);
  EXPECT_TRUE(round_trips(topics::kAgentStatus, st));

  msg::ParticleCloud pc;
  pc.robot_id("r2");
  pc.tick(9);
  pc.x({0.1f, -0.5f});
  pc.y({0.2f, 0.7f});
  EXPECT_TRUE(round_trips(topics::kParticles, pc, "r2"));
}

// wait_for_reader wakes on the writer's publication-matched event: false while no reader
// exists, true once one is made (here by another thread, after the wait began), at once when
// one is already matched, and the sample written then reaches that reader.
TEST_F(ContractTest, WaitForReaderReturnsWhenAReaderMatches) {
  using namespace std::chrono_literals;
  auto writer = a_.writer(topics::kTeleop, "r1");
  EXPECT_FALSE(writer.wait_for_reader(300ms));
  std::unique_ptr<Reader<msg::TeleopCommand>> reader;
  std::thread late([&] {
    std::this_thread::sleep_for(300ms);
    reader = b_.reader(topics::kTeleop, "r1");
  });
  const bool matched = writer.wait_for_reader(30s);
  late.join();
  ASSERT_TRUE(matched);
  EXPECT_GE(writer.matched(), 1);
  EXPECT_TRUE(writer.wait_for_reader(0ms));

  msg::TeleopCommand t;
  t.robot_id("r1");
  t.sequence_number(1);
  ASSERT_TRUE(writer.write(t));
  DataWaiter waiter;
  waiter.attach(*reader);
  std::optional<msg::TeleopCommand> got;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!got && std::chrono::steady_clock::now() < deadline) {
    waiter.wait(100ms);
    reader->take([&](const msg::TeleopCommand& m) { got = m; });
  }
  ASSERT_TRUE(got) << "the one sample written after the match did not arrive";
  EXPECT_EQ(*got, t);
}

TEST_F(ContractTest, SimTopicsRoundTrip) {
  msg::SimTruth t;
  t.tick(3);
  t.ball().x(0.2);
  msg::RobotTruth r;
  r.robot_id("r3");
  r.team(msg::TEAM_YELLOW);
  r.pose().y(-0.4);
  t.robots().push_back(r);
  EXPECT_TRUE(round_trips(topics::kSimTruth, t));

  msg::GameState g;
  g.episode(4);
  g.seed(1234);
  g.phase(msg::PHASE_GOAL);
  g.score_blue(1);
  g.last_event("goal");
  EXPECT_TRUE(round_trips(topics::kGameState, g));

  msg::SimControl c;
  c.request_id(1);
  c.command(msg::SIM_RESET);
  c.seed(77);
  c.scenario("deploy/scenarios/test2.yaml");
  EXPECT_TRUE(round_trips(topics::kSimControl, c));
}

TEST_F(ContractTest, NonFiniteAndOutOfRangeSamplesAreRejectedAndCounted) {
  msg::MotionCommand c;
  c.robot_id("r1");
  c.forward(std::numeric_limits<float>::quiet_NaN());
  std::uint64_t rejected = 0;
  EXPECT_FALSE(round_trip(topics::kCommand, c, "r1", &rejected));
  EXPECT_GE(rejected, 1u);

  msg::PoseEstimate p;
  p.robot_id("r1");
  p.pose().x(std::numeric_limits<double>::infinity());
  EXPECT_FALSE(is_valid(p));
  p.pose().x(0.0);
  EXPECT_TRUE(is_valid(p));
  p.robot_id("R1!");
  EXPECT_FALSE(is_valid(p));

  msg::MotionCommand big;
  big.robot_id("r1");
  big.turn(3.0f);  // axes are normalised to [-1, 1]
  EXPECT_FALSE(is_valid(big));
  msg::RobotSensing s;
  s.robot_id("r1");
  msg::LandmarkDetection l;
  l.range(-1.0f);
  s.landmarks().push_back(l);
  EXPECT_FALSE(is_valid(s));

  msg::ParticleCloud cloud;
  cloud.robot_id("r1");
  cloud.x({0.1f, 0.2f});
  cloud.y({0.3f});
  EXPECT_FALSE(is_valid(cloud));  // x and y must pair up
  cloud.y({0.3f, std::numeric_limits<float>::quiet_NaN()});
  EXPECT_FALSE(is_valid(cloud));
  cloud.y({0.3f, 0.4f});
  EXPECT_TRUE(is_valid(cloud));
}

}  // namespace
}  // namespace tacit::contract
