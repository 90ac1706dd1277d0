# Evaluation of get object alone (issue 3): the learnt behaviour, 50 seeded starts; an
# episode succeeds when r1 reaches the ball (objective reach_ball) before the timeout.
# Keys documented in test2.yaml.
name: eval_get_object
clock: lockstep
sensing: detections
episodes: 50
objective: reach_ball
episode_timeout_s: 30
seed: 101
attacking_team: blue
ball:
  start: {x: [-0.8, 0.8], y: [-0.6, 0.6]}
robots:
  - id: r1
    team: blue
    config: agents/learnt_get_object.yaml
    start: {x: [-0.85, 0.85], y: [-0.6, 0.6], theta_deg: [-180, 180]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
