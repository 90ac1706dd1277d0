# Test 1 (sec. IV), R1: avoid object (nearest robot) and move in parallel (nearest teammate).
controller: arbiter
behaviors:
  avoid: {name: avoid_object, casebase: casebases/avoid_object.csv, bind: {object: nearest_robot}}
  parallel: {name: move_in_parallel, casebase: casebases/move_in_parallel.csv, bind: {object: nearest_teammate}}
# Avoid object takes control when a robot is in the moving direction within 0.8 m, not the
# paper's 50 cm: the behaviour was trained (teleop demonstrator) to step aside from 0.8 m
# ahead, at most at 0.6 forward; triggered at 0.5 m, it crawls round R3 with too little
# room, and R1, as fast as R2, cannot make up the lost ground (test 1, seed 1, 100 episodes:
# R1 ends parallel 0.85 with 0.8 m, 0.54 with 0.5 m; 0.7-1.0 m with cones of 0.6-0.9 rad
# instead of 0.5 gave 0.77-0.82).
# wall_margin_m: avoid object sees R3, not the wall (Table I), and with R3 on R1's line by
# the wall it stepped R1 into the wall and held it there behind R3; within 0.3 m of a wall
# the upper layer (which knows the field) takes that step the other way, round the open side
# (seed 1, 100 episodes: R1 ends parallel 0.84 without, 0.88 with; 0.92 with it and the move
# in parallel retrained to push out by the wall; margins 0.2 and 0.45 gave 0.89).
layers:
  - override: {behavior: avoid, when: "obstacle_ahead(0.8)", wall_margin_m: 0.3}
  - parallel:
      - {behavior: parallel}
avoid_collision: {enabled: true}
