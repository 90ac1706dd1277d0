# avoid_object, learnt from demonstration, driving the robot alone, with the analytical avoid
# collision on top.
controller: learnt_behavior
behavior:
  name: avoid_object
  casebase: casebases/avoid_object.csv
  bind: {object: nearest_robot}
