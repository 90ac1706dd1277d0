# Evaluation of go_sideline alone (issue 3): the learnt behaviour from 50 seeded starts;
# success: objective reach_sideline before the timeout. Keys documented in test2.yaml.
name: eval_go_sideline
clock: lockstep
sensing: detections
episodes: 50
objective: reach_sideline
episode_timeout_s: 25
seed: 301
attacking_team: blue
ball:
  start: {x: [0.85, 0.9], y: [-0.05, 0.05]}
robots:
  - id: r1
    team: blue
    config: agents/learnt_go_sideline.yaml
    start: {x: [-0.85, 0.2], y: [-0.6, 0.6], theta_deg: [-120, 120]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
