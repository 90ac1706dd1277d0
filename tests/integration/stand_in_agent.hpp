#pragma once
// A test playing a robot's agent for a lockstep sim: it answers each tick's sensing with a
// command (and a status), so the sim runs without a real agent process.

#include <memory>
#include <string>

#include "tacit/contract/dds.hpp"

namespace tacit::testing {

class StandInAgent {
 public:
  StandInAgent(contract::Participant& participant, const std::string& robot)
      : robot_(robot),
        sensing_(participant.reader(contract::topics::kSensing, robot)),
        cmd_out_(participant.writer(contract::topics::kCommand, robot)),
        status_out_(participant.writer(contract::topics::kAgentStatus, robot)) {}

  // Answers every tick heard since the last call with `forward` (nothing else moves).
  void answer(float forward = 0.0f) {
    sensing_->take([&](const msg::RobotSensing& s) {
      msg::MotionCommand c;
      c.robot_id(robot_);
      c.tick(s.tick());
      c.stamp(s.stamp());
      c.forward(forward);
      cmd_out_.write(c);
      msg::AgentStatus st;
      st.robot_id(robot_);
      st.tick(s.tick());
      st.stamp(s.stamp());
      status_out_.write(st);
    });
  }

 private:
  std::string robot_;
  std::unique_ptr<contract::Reader<msg::RobotSensing>> sensing_;
  contract::Writer<msg::MotionCommand> cmd_out_;
  contract::Writer<msg::AgentStatus> status_out_;
};

}  // namespace tacit::testing
