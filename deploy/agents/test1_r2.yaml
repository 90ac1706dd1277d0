# Test 1 (sec. IV), R2: get object (ball), then, holding it, get object (enemy goal). As
# conditions rather than a one-way sequence, so a robot that loses the ball goes back for it
# (as a sequence, 14 of 40 seeded episodes timed out with R2 in the goal without the ball).
controller: arbiter
behaviors:
  get_ball: {name: get_object, casebase: casebases/get_object.csv, bind: {object: ball}}
  get_goal: {name: get_object, casebase: casebases/get_object.csv, bind: {object: enemy_goal}}
layers:
  - parallel:
      - {behavior: get_ball, when: "not has_ball"}
      - {behavior: get_goal, when: "has_ball"}
avoid_collision: {enabled: true}
