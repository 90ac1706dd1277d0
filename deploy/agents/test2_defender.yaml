# Test 2 (sec. IV), defender R3: defend object, its own goal against the enemy (Table I: the
# enemy with the ball; bound to the nearest enemy), all the time rather than only while an
# enemy is seen with the ball: it stands between that enemy and the goal before the enemy
# has the ball, and an enemy it does not know of is looked for (defend object turns). No
# avoid collision: the defender's job is to stand in the way and hold its ground, and the
# analytical stop took the push out of the block (a dribbler walked it back into its goal).
controller: arbiter
behaviors:
  defend: {name: defend_object, casebase: casebases/defend_object.csv, bind: {object1: own_goal, object2: nearest_opponent}}
layers:
  - parallel:
      - {behavior: defend}
avoid_collision: {enabled: false}
world_model: {opponent_forget_s: 2.0, opponent_merge_m: 0.5}
