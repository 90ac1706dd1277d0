# Training scenario for move_in_parallel (deploy/tacit train; keys documented in test2.yaml).
# The trainee r1 is driven by tacit-teleop; runs restart from varied starts when the
# trainer asks (sim/control reset), and the trainer stops the sim when it is done.
name: train_move_in_parallel
clock: lockstep
truth_readers: 1  # the trainer (tacit-teleop): the first episode waits for it
sensing: detections
episodes: 100000
episode_timeout_s: 25
seed: 14
attacking_team: blue
ball:
  start: {x: [-0.2, 0.4], y: [-0.4, 0.4]}
robots:
  - id: r1
    team: blue
    config: agents/trainee.yaml
    start: {x: [-0.85, -0.3], y: [-0.6, 0.6], theta_deg: [-60, 60]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
  - id: r2
    team: blue
    config: agents/placeholder_attacker.yaml
    start: {x: [-0.85, -0.4], y: [-0.3, 0.3], theta_deg: [-30, 30]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
