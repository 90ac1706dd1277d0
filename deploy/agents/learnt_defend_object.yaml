# defend_object, learnt from demonstration, driving the robot alone, with the analytical avoid
# collision on top.
controller: learnt_behavior
behavior:
  name: defend_object
  casebase: casebases/defend_object.csv
  bind: {object1: own_goal, object2: nearest_opponent}
# Pushing against the attacker (or pushed back), the legs report steps the robot does not
# make: while a robot is believed within 0.4 m (or a wall within 0.2 m), 80 % of the particles
# take only a random share of each step's odometry, backwards too,
# and the landmarks choose (as agents/trainee_defend_object.yaml, which recorded the cases).
localization: {odom_slip_fraction: 0.8, odom_slip_min_scale: -1.0, odom_slip_contact_m: 0.4}
