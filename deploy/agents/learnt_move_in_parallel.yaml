# move_in_parallel, learnt from demonstration, driving the robot alone, with the analytical avoid
# collision on top.
controller: learnt_behavior
behavior:
  name: move_in_parallel
  casebase: casebases/move_in_parallel.csv
  bind: {object: nearest_teammate}
