# Training scenario for avoid_object (deploy/tacit train; keys documented in test2.yaml).
# The trainee r1 is driven by tacit-teleop; runs restart from varied starts when the
# trainer asks (sim/control reset), and the trainer stops the sim when it is done.
name: train_avoid_object
clock: lockstep
truth_readers: 1  # the trainer (tacit-teleop): the first episode waits for it
sensing: detections
episodes: 100000
episode_timeout_s: 25
seed: 12
attacking_team: blue
ball:
  start: {x: [0.85, 0.9], y: [0.65, 0.7]}
robots:
  - id: r1
    team: blue
    config: agents/trainee_avoid_object.yaml
    # Wider than eval_avoid_object.yaml's starts: some runs begin close to the obstacle, or
    # beside it, or turned further, so the case-base also covers a robot suddenly in the way
    # (test 2: a teammate, a defender moving in).
    start: {x: [-0.85, -0.25], y: [-0.45, 0.45], theta_deg: [-40, 40]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
  - id: r3
    team: yellow
    config: agents/stopped.yaml
    start: {x: [-0.15, 0.25], y: [-0.25, 0.25], theta_deg: [-180, 180]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
