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
#   episode_timeout_s  required, sim time after which an episode ends as a timeout
#   seed               required, integer >= 0: base seed of the random episode starts
#   attacking_team     blue (default) | yellow: whose goal ends an episode as a success
#   command_timeout_s  a robot stops when its last command is older (realtime; default 0.3)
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
#

# Test 1 (sec. IV): R1 runs avoid object (nearest robot) and move in parallel (nearest
# teammate); R2 gets the ball, then the enemy goal; R3 is stopped and works as an obstacle.
# As in Fig. 3c, R3 stands in R1's way, not in R2's: on the place R1 keeps beside R2 on R2's
# way from the ball to the goal (y = 0.6, the trained 0.6 m from R2 near y = 0), in the half
# R2 crosses with the ball, and R1 avoids it and returns to its place beside R2 (Fig. 3d).
# R3 stands on that line or just beyond it, towards the wall: avoid object (Table I: the
# obstacle's range and bearing, no wall) steps away from the side the obstacle is on, so with
# R3 just inside R1's line R1 stepped towards the wall, where there is no room to pass, and
# was held there (seed 1, 100 episodes, R3 at y in [0.4, 0.6]: R1 ends parallel 0.47 with the
# 0.8 m trigger of agents/test1_r1.yaml, 0.35 with 0.5 m; here 0.60 and 0.42 with the move
# in parallel of the unit-vector trainer, 0.85 and 0.54 with the per-axis one).
name: test1
clock: lockstep
sensing: detections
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
    config: agents/test1_r1.yaml
    start: {x: [-0.9, -0.5], y: [0.2, 0.6], theta_deg: [-30, 30]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9, speed_scale: 1.0, turn_bias_deg_per_m: 0}
  - id: r2
    team: blue
    config: agents/test1_r2.yaml
    start: {x: [-0.9, -0.5], y: [-0.6, -0.2], theta_deg: [-30, 30]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9, speed_scale: 1.0, turn_bias_deg_per_m: 0}
  - id: r3
    team: yellow
    config: agents/stopped.yaml
    start: {x: [0.0, 0.5], y: [0.6, 0.65], theta_deg: [-180, 180]}
    noise: {velocity_fraction: 0.05, odometry_fraction: 0.05, range_fraction: 0.05, bearing_deg: 2, detection_probability: 0.9, speed_scale: 1.0, turn_bias_deg_per_m: 0}
# The judge (tacit-eval's ParallelJudge): R1 ends parallel when, on the last frame (R2's goal),
# its centre is 0.6 +- 0.15 m from R2's (Euclidean; 0.6 m is move in parallel's trained
# distance, the paper gives no number). Read laterally (|dy| in the band) it would be stricter:
# 0.435 against 0.877 (seeds 1-4, 100 ep, on 352952c). Of those runs' 49 misses, 25 pass R3
# and end 0.39-0.45 m from R2, 20 never pass it; misses are 7 % with R3 at x < 0.3, 27 % at
# x >= 0.4: R1 passes R3 on R2's side, ~0.29 m from R2 and 0.2-0.3 m behind it, and R2 scores
# ~1 s later; no faster than R2 and strafing at 0.15 m/s, R1 cannot get back out in time.
evaluate:
  parallel:
    - {robot: r1, reference: r2, distance_m: 0.6, tolerance_m: 0.15}
