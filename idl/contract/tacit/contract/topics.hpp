#pragma once
// Every topic of Tacit, in one table: its name, its type, and the XML QoS profiles
// (deploy/dds/tacit_profiles.xml) its writers and readers use. No topic name or QoS is
// written anywhere else. Per-robot topics carry the robot id in the name so DDS Security
// permissions can say who may write what. A new topic also needs its writers and readers in
// access.cpp (the DDS Security policy), or secure runs cannot use it.

#include <string>
#include <string_view>

#include "tacit_msgs/tacit_msgs.h"
#include "tacit_msgs/tacit_msgsPubSubTypes.h"

namespace tacit::contract {

template <typename Msg, typename PubSub>
struct Topic {
  using Message = Msg;
  using Type = PubSub;
  std::string_view pattern;         // "{robot}" stands for the robot id
  std::string_view writer_profile;  // data_writer profile_name
  std::string_view reader_profile;  // data_reader profile_name
  // A shared topic keyed by robot: each writer publishes in the DDS partition named after
  // its robot, and readers take a sample only when its robot_id is that partition, so
  // DDS Security permissions (topic + partition) decide who may speak for which robot.
  bool robot_partition = false;
  bool per_robot() const { return pattern.find("{robot}") != std::string_view::npos; }
};

namespace topics {
using namespace tacit::msg;
// robot hardware (or sim bridge) -> agent
inline constexpr Topic<RobotSensing, RobotSensingPubSubType> kSensing{
    "robot/{robot}/sensing", "sensing_writer", "sensing_reader"};
// agent -> robot hardware (or sim bridge)
inline constexpr Topic<MotionCommand, MotionCommandPubSubType> kCommand{
    "robot/{robot}/cmd", "command_writer", "command_reader"};
// teleop -> agent
inline constexpr Topic<TeleopCommand, TeleopCommandPubSubType> kTeleop{
    "robot/{robot}/teleop", "teleop_writer", "teleop_reader"};
// agent (in training mode) -> recorder
inline constexpr Topic<TrainingSample, TrainingSamplePubSubType> kTrainingSample{
    "robot/{robot}/training", "reliable_writer", "reliable_reader"};
// agent -> team (keyed by robot_id)
inline constexpr Topic<PoseEstimate, PoseEstimatePubSubType> kTeamPose{"team/pose", "pose_writer",
                                                                       "pose_reader", true};
// agent -> viewers, recorder
inline constexpr Topic<AgentStatus, AgentStatusPubSubType> kAgentStatus{
    "agent/status", "telemetry_writer", "telemetry_reader", true};
// agent -> viewers (keyed by robot_id)
inline constexpr Topic<ParticleCloud, ParticleCloudPubSubType> kParticles{
    "agent/particles", "telemetry_writer", "telemetry_reader", true};
// sim bridge -> viewers, evaluation
inline constexpr Topic<SimTruth, SimTruthPubSubType> kSimTruth{"sim/truth", "telemetry_writer",
                                                               "telemetry_reader"};
inline constexpr Topic<GameState, GameStatePubSubType> kGameState{"sim/game_state", "state_writer",
                                                                  "state_reader"};
// evaluation / tools -> sim bridge
inline constexpr Topic<SimControl, SimControlPubSubType> kSimControl{
    "sim/control", "reliable_writer", "reliable_reader"};
}  // namespace topics

// The concrete topic name for a robot ("robot/r1/cmd"); robot is ignored for shared topics.
template <typename Msg, typename PubSub>
std::string topic_name(const Topic<Msg, PubSub>& topic, std::string_view robot) {
  std::string name(topic.pattern);
  const auto at = name.find("{robot}");
  if (at != std::string::npos) name.replace(at, 7, robot);
  return name;
}

// Robot ids are short lowercase identifiers ([a-z0-9_]{1,16}): they become topic names.
bool valid_robot_id(std::string_view id);

}  // namespace tacit::contract
