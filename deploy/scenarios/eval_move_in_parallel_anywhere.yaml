# Evaluation of move_in_parallel alone (issue 3), from anywhere: r1 starts anywhere in its
# half, so the share of time in band includes getting there (eval_move_in_parallel.yaml
# starts beside the teammate and measures the keeping). Keys in test2.yaml.
name: eval_move_in_parallel_anywhere
clock: lockstep
sensing: detections
episodes: 50
episode_timeout_s: 25
seed: 302
attacking_team: blue
ball:
  start: {x: [-0.2, 0.4], y: [-0.4, 0.4]}
robots:
  - id: r1
    team: blue
    config: agents/learnt_move_in_parallel.yaml
    start: {x: [-0.85, -0.3], y: [-0.6, 0.6], theta_deg: [-60, 60]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
  - id: r2
    team: blue
    config: agents/placeholder_attacker.yaml
    start: {x: [-0.85, -0.4], y: [-0.3, 0.3], theta_deg: [-30, 30]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
evaluate:
  parallel:
    - {robot: r1, reference: r2, distance_m: 0.6, tolerance_m: 0.15}
