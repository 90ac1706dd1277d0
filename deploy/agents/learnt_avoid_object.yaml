# avoid_object, learnt from demonstration, driving the robot alone, with the analytical avoid
# collision on top.
controller: learnt_behavior
behavior:
  name: avoid_object
  casebase: casebases/avoid_object.csv
  bind: {object: nearest_robot}
# Beside the obstacle and past it, the camera (head scanning +-97 deg) loses it well before
# the robot is 0.35 m past (pass_obstacle); with the default 2 s memory the behaviour then has
# no object and the robot stands still short of the line (most of its failures before). 4 s
# is 1 m at full speed: more than the ~0.6 m from where the scanning camera may last see it.
world_model: {opponent_forget_s: 4.0}
