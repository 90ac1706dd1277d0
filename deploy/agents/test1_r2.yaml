# Test 1 (sec. IV), R2: in sequence, get object (ball), then, holding it, get object (enemy
# goal). A robot that loses the ball on the way goes back a step, for it (back_when).
controller: arbiter
behaviors:
  get_ball: {name: get_object, casebase: casebases/get_object.csv, bind: {object: ball}}
  get_goal: {name: get_object, casebase: casebases/get_object.csv, bind: {object: enemy_goal}}
layers:
  - sequence:
      - {behavior: get_ball, until: has_ball}
      - {behavior: get_goal, back_when: "not has_ball"}
avoid_collision: {enabled: true}
