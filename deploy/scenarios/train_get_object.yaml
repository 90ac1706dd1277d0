# Training scenario for get_object (deploy/tacit train; keys documented in test2.yaml).
# The trainee starts anywhere, facing anywhere: a narrower start (Fig. 2a-like, facing the
# ball) gives fewer cases but leaves the behaviour without answers close to the ball at
# large bearings, where it then orbits the ball (test 2: 43 % against 73 %).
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
  start: {x: [-0.8, 0.8], y: [-0.6, 0.6]}
robots:
  - id: r1
    team: blue
    config: agents/trainee.yaml
    start: {x: [-0.85, 0.85], y: [-0.6, 0.6], theta_deg: [-180, 180]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
