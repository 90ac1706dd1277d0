# defend_object, learnt from demonstration, driving the robot alone, with the analytical avoid
# collision on top.
controller: learnt_behavior
behavior:
  name: defend_object
  casebase: casebases/defend_object.csv
  bind: {object1: own_goal, object2: nearest_opponent}
