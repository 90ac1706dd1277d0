# Test 2 (sec. IV), defender R3: defend object (own goal against the nearest enemy) while
# an enemy has the ball; otherwise it stands.
controller: arbiter
behaviors:
  defend: {name: defend_object, casebase: casebases/defend_object.csv, bind: {object1: own_goal, object2: nearest_opponent}}
layers:
  - parallel:
      - {behavior: defend, when: "enemy_has_ball"}
avoid_collision: {enabled: true}
