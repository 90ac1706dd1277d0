# defend_object, learnt from demonstration, driving the robot alone, with the analytical avoid
# collision on top.
controller: learnt_behavior
behavior:
  name: defend_object
  casebase: casebases/defend_object.csv
  bind: {object1: own_goal, object2: ball}
# An unseen ball is forgotten after 1 s (then defend object turns to find it) rather than
# defended against where it was.
world_model: {ball_forget_s: 1.0}
