# Training scenario for get_object (deploy/tacit train; keys documented in test2.yaml).
# Like Fig. 2a: the trainee starts in its own half, roughly facing up the field, and walks
# to a ball placed ahead of it from varied positions.
# The trainee r1 is driven by tacit-teleop; runs restart from varied starts when the
# trainer asks (sim/control reset), and the trainer stops the sim when it is done.
name: train_get_object
clock: lockstep
sensing: detections
episodes: 100000
episode_timeout_s: 25
seed: 11
attacking_team: blue
ball:
  start: {x: [0.0, 0.8], y: [-0.6, 0.6]}
robots:
  - id: r1
    team: blue
    config: agents/trainee.yaml
    start: {x: [-0.85, -0.3], y: [-0.6, 0.6], theta_deg: [-45, 45]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
