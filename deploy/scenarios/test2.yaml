# Scenario for the Tacit sim bridge (loaded by tacit::sim::Scenario::load; every error names
# file, line and key). SI units; angles in degrees (keys ending in _deg). Keys:
#   name               required, non-empty string
#   clock              required, lockstep (advance when every agent answered) | realtime
#   sensing            detections (default): the sim reports what each robot sees, ready-made |
#                      camera: the sim renders each robot's camera image and the agent perceives
#   camera:            optional, sensing: camera only
#     pixel_noise      grey levels (std dev) of noise on every pixel (default 3, [0, 100])
#     exposure_s       motion blur: smear by turn rate * exposure (default 0.004, [0, 0.1])
#   control_period_s   one tick: sensing out, command in (default 0.1, range [0.001, 10])
#   physics_substeps   Box2D steps per tick (default 10, [1, 1000])
#   episodes           how many episodes to run (default 1, >= 1)
#   truth_readers      lockstep: the warm-up lasts (at most 10 s) until this many readers of
#                      sim/truth have matched (default 0; 1 in train_*.yaml: the trainer)
#   episode_timeout_s  required, sim time after which an episode ends as a timeout
#   seed               required, integer >= 0: base seed of the random episode starts
#   attacking_team     blue (default) | yellow: whose goal ends an episode as a success
#   command_timeout_s  a robot stops when its last command is older (realtime; default 0.3)
#   secure             true: DDS Security for every process the launcher starts (default
#                      false; deploy/SECURITY.md)
#   ball:              required
#     start: {x: [min, max], y: [min, max]}   uniform start region (a number = fixed value),
#                                             inside the field (x in [-1, 1], y in [-0.75, 0.75])
#     kick_speed_mps   ball speed of a kick (default 1.4)
#     pass_speed_mps   ball speed of a pass (default 1.0)
#   robots:            required, non-empty list (at most 15) of
#     - id             required, unique, [a-z0-9_]+
#       team           required, blue | yellow (blue defends -x, yellow defends +x)
#       config         required, agent config; relative paths resolve against deploy/
#       start: {x: [min, max], y: [min, max], theta_deg: [min, max]}
#                      required; centres at least 0.1 m inside the walls
#       noise:         optional; every key optional (defaults shown in test2.yaml)
#         velocity_fraction      per-step multiplicative noise on the executed velocity [0, 1]
#         odometry_fraction      reported odometry error per unit moved [0, 1]
#         range_fraction         detection range noise, fraction of the range [0, 1]
#         bearing_deg            detection bearing noise (std dev) [0, 90]
#         detection_probability  chance an object in view is reported [0, 1]
#         speed_scale            systematic bias: executed / commanded speed [0.1, 2]
#         turn_bias_deg_per_m    systematic bias: yaw per metre walked, + veers left
#   objective          score (default) | reach_ball | pass_obstacle | reach_sideline
#   evaluate:          optional; what tacit-eval judges from ground truth besides the outcome
#     parallel: [{robot, reference, distance_m (0.6), tolerance_m (0.15)}]
#                      share of time |distance(robot, reference) - distance_m| <= tolerance_m,
#                      and whether the episode ends so (test 1: R1 ends parallel to R2)
#     defend: [{robot, tolerance_m (0.15)}]
#                      the robot ends between the attacker (the ball holder, else the
#                      opponent nearest its goal) and its own goal: inside the goal-attacker
#                      segment, within tolerance_m of it; a goal against it is a failure
#
# Test 2 of the paper (sec. IV, Fig. 4): two blue attackers vs one yellow defender.

name: test2
clock: lockstep
sensing: camera
control_period_s: 0.1
physics_substeps: 10
episodes: 1
episode_timeout_s: 60
seed: 1
attacking_team: blue
command_timeout_s: 0.3
ball:
  start: {x: [-0.1, 0.1], y: [-0.1, 0.1]}
  kick_speed_mps: 1.4
  pass_speed_mps: 1.0
robots:
  - id: r1
    team: blue
    config: agents/test2_attacker.yaml
    start: {x: [-0.9, -0.5], y: [0.2, 0.6], theta_deg: [-30, 30]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9, speed_scale: 1.0, turn_bias_deg_per_m: 0}
  - id: r2
    team: blue
    config: agents/test2_attacker.yaml
    start: {x: [-0.9, -0.5], y: [-0.6, -0.2], theta_deg: [-30, 30]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9, speed_scale: 1.0, turn_bias_deg_per_m: 0}
  - id: r3
    team: yellow
    config: agents/test2_defender.yaml
    start: {x: [0.6, 0.8], y: [-0.2, 0.2], theta_deg: [150, 210]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9, speed_scale: 1.0, turn_bias_deg_per_m: 0}
evaluate:
  defend:
    - {robot: r3}
