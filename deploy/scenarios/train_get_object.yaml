# Training scenario for get_object (deploy/tacit train; keys documented in test2.yaml).
# The sim places the trainee anywhere, facing anywhere; the trainer (teleop/demonstrator) takes
# only the starts it would place the robot at (Fig. 2a): walk-ups 0.4-1.2 m from the ball,
# facing it within 40 deg, and every 6th run 0.28-0.4 m from it with the ball 50-130 deg off,
# to show the turn on the spot. It asks for another start at once otherwise (nothing of a
# turned-down start is recorded, and it is not counted as training time).
# The trainee r1 is driven by tacit-teleop; runs restart from varied starts when the
# trainer asks (sim/control reset), and the trainer stops the sim when it is done.
name: train_get_object
clock: lockstep
truth_readers: 1  # the trainer (tacit-teleop): the first episode waits for it
sensing: detections
episodes: 100000
episode_timeout_s: 25
seed: 11
attacking_team: blue
ball:
  start: {x: [-0.8, 0.8], y: [-0.6, 0.6]}
robots:
  - id: r1
    team: blue
    config: agents/trainee.yaml
    start: {x: [-0.85, 0.85], y: [-0.6, 0.6], theta_deg: [-180, 180]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
