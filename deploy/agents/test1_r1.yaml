# Test 1 (sec. IV), R1: avoid object (nearest robot) and move in parallel (nearest teammate).
controller: arbiter
behaviors:
  avoid: {name: avoid_object, casebase: casebases/avoid_object.csv, bind: {object: nearest_robot}}
  parallel: {name: move_in_parallel, casebase: casebases/move_in_parallel.csv, bind: {object: nearest_teammate}}
layers:
  - override: {behavior: avoid, when: "obstacle_ahead(0.5)"}
  - parallel:
      - {behavior: parallel}
avoid_collision: {enabled: true}
