#pragma once
// Checks at the DDS boundary: a sample with non-finite or out-of-range values, or a
// malformed robot id, is rejected (and counted by the reader), never acted on.

#include "tacit_msgs/tacit_msgs.h"

namespace tacit::contract {

bool is_valid(const msg::RobotSensing& s);
bool is_valid(const msg::PoseEstimate& s);
bool is_valid(const msg::MotionCommand& s);
bool is_valid(const msg::TeleopCommand& s);
bool is_valid(const msg::AgentStatus& s);
bool is_valid(const msg::ParticleCloud& s);
bool is_valid(const msg::SimTruth& s);
bool is_valid(const msg::GameState& s);
bool is_valid(const msg::SimControl& s);
bool is_valid(const msg::TrainingSample& s);

}  // namespace tacit::contract
