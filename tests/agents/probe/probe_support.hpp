#pragma once
// Shared by the in-process probes (diagnostics, not tests): what an agent makes of the sim's
// ready-made sensing, without DDS (the agent itself converts from the DDS message).

#include "tacit/agent/agent_core.hpp"
#include "tacit/sim/world.hpp"

namespace tacit::probe {

inline agent::Perception to_perception(const sim::SensingFrame& f, double stamp_s) {
  agent::Perception p;
  p.stamp_s = stamp_s;
  p.odometry = f.odometry;
  p.holding_ball = f.holding_ball;
  for (std::size_t k = 0; k < f.landmark_count; ++k) {
    p.landmarks.push_back(
        {f.landmarks[k].landmark_id, f.landmarks[k].range_m, f.landmarks[k].bearing_rad});
  }
  for (std::size_t k = 0; k < f.object_count; ++k) {
    p.objects.push_back({f.objects[k].kind == sim::ObjectKind::kBall, f.objects[k].team,
                         f.objects[k].bearing_rad, f.objects[k].range_m});
  }
  return p;
}

}  // namespace tacit::probe
