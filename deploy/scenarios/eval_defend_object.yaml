# Evaluation of defend_object alone (issue 3): the learnt yellow r1 against the scripted
# attacker r2 (the training partner); tacit-eval reports how often r1 ends between the
# attacker and its own goal (a goal against it counts as not defended). Keys in test2.yaml.
name: eval_defend_object
clock: lockstep
sensing: detections
episodes: 50
episode_timeout_s: 25
seed: 401
attacking_team: blue
ball:
  start: {x: [-0.3, 0.3], y: [-0.5, 0.5]}
robots:
  - id: r1
    team: yellow
    config: agents/learnt_defend_object.yaml
    start: {x: [0.3, 0.85], y: [-0.6, 0.6], theta_deg: [90, 270]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
  - id: r2
    team: blue
    config: agents/placeholder_attacker.yaml
    start: {x: [-0.85, -0.4], y: [-0.6, 0.6], theta_deg: [-45, 45]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9}
evaluate:
  defend:
    - {robot: r1, tolerance_m: 0.15}
