# Corrective rounds of defend_object's training (deploy/tacit train; keys documented in
# test2.yaml): as train_defend_object.yaml, but the trainee r1 drives with the case-base
# learnt so far and tacit-teleop's trainer corrects it (agents/trainee_defend_object_corrective.yaml).
name: train_defend_object_corrective
clock: lockstep
truth_readers: 1  # the trainer (tacit-teleop): the first episode waits for it
sensing: detections
episodes: 100000
episode_timeout_s: 25
seed: 15
attacking_team: blue
ball:
  start: {x: [-0.3, 0.3], y: [-0.5, 0.5]}
robots:
  - id: r1
    team: yellow
    config: agents/trainee_defend_object_corrective.yaml
    start: {x: [0.3, 0.85], y: [-0.6, 0.6], theta_deg: [90, 270]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
  - id: r2
    team: blue
    config: agents/placeholder_attacker.yaml
    start: {x: [-0.85, -0.4], y: [-0.6, 0.6], theta_deg: [-45, 45]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
