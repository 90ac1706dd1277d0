# Test 2 of the paper (see test2.yaml for every key) with DDS Security on: every process the
# launcher starts authenticates with its own certificate, topics are encrypted and each
# participant may write only what its permissions allow (deploy/SECURITY.md).

name: test2_secure
secure: true
clock: lockstep
sensing: camera
control_period_s: 0.1
physics_substeps: 10
episodes: 1
episode_timeout_s: 60
seed: 1
attacking_team: blue
command_timeout_s: 0.3
ball:
  start: {x: [-0.1, 0.1], y: [-0.1, 0.1]}
  kick_speed_mps: 1.4
  pass_speed_mps: 1.0
robots:
  - id: r1
    team: blue
    config: agents/test2_attacker.yaml
    start: {x: [-0.9, -0.5], y: [0.2, 0.6], theta_deg: [-30, 30]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9, speed_scale: 1.0, turn_bias_deg_per_m: 0}
  - id: r2
    team: blue
    config: agents/test2_attacker.yaml
    start: {x: [-0.9, -0.5], y: [-0.6, -0.2], theta_deg: [-30, 30]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9, speed_scale: 1.0, turn_bias_deg_per_m: 0}
  - id: r3
    team: yellow
    config: agents/test2_defender.yaml
    start: {x: [0.6, 0.8], y: [-0.2, 0.2], theta_deg: [150, 210]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9, speed_scale: 1.0, turn_bias_deg_per_m: 0}
evaluate:
  defend:
    - {robot: r3}
