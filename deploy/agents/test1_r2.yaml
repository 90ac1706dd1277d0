# Test 1 (sec. IV), R2: get object (ball), then, holding it, get object (enemy goal).
controller: arbiter
behaviors:
  get_ball: {name: get_object, casebase: casebases/get_object.csv, bind: {object: ball}}
  get_goal: {name: get_object, casebase: casebases/get_object.csv, bind: {object: enemy_goal}}
layers:
  - sequence:
      - {behavior: get_ball, until: has_ball}
      - {behavior: get_goal}
avoid_collision: {enabled: true}
