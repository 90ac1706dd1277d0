# go_sideline, learnt from demonstration, driving the robot alone, with the analytical avoid
# collision on top.
controller: learnt_behavior
behavior:
  name: go_sideline
  casebase: casebases/go_sideline.csv
