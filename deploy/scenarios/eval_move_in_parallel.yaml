# Evaluation of move_in_parallel alone (issue 3): the learnt r1 starts beside its teammate r2
# (the scripted training partner, which gets the ball and dribbles it up the field) at about
# the trained distance, 0.6 m, and must keep it; tacit-eval reports the share of time within
# 15 cm of it (eval_move_in_parallel_anywhere.yaml starts r1 anywhere). Keys in test2.yaml.
name: eval_move_in_parallel
clock: lockstep
sensing: detections
episodes: 50
episode_timeout_s: 25
seed: 301
attacking_team: blue
ball:
  start: {x: [-0.2, 0.4], y: [-0.4, 0.4]}
robots:
  - id: r1
    team: blue
    config: agents/learnt_move_in_parallel.yaml
    start: {x: [-0.8, -0.6], y: [0.5, 0.6], theta_deg: [-30, 30]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
  - id: r2
    team: blue
    config: agents/placeholder_attacker.yaml
    start: {x: [-0.8, -0.6], y: [-0.05, 0.05], theta_deg: [-30, 30]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
evaluate:
  parallel:
    - {robot: r1, reference: r2, distance_m: 0.6, tolerance_m: 0.15}
