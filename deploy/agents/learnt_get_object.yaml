# get object, learnt from demonstration, driving the robot alone (bound to the ball), with
# the analytical avoid collision on top.
controller: learnt_behavior
behavior:
  name: get_object
  casebase: casebases/get_object.csv
  bind: {object: ball}
