# Test 2 (sec. IV), defender R3: defend object (its own goal against the ball, which the
# enemy carries) while an enemy has the ball, or while it does not know where the ball is
# (defend object then turns to find it); otherwise it stands. An unseen ball is forgotten
# after 1 s rather than defended against where it was.
controller: arbiter
behaviors:
  defend: {name: defend_object, casebase: casebases/defend_object.csv, bind: {object1: own_goal, object2: ball}}
layers:
  - parallel:
      - {behavior: defend, when: "enemy_has_ball or not ball_known"}
avoid_collision: {enabled: true}
world_model: {ball_forget_s: 1.0}
