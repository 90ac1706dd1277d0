# Test 2 (sec. IV), defender R3: defend object, its own goal against the enemy (Table I: the
# enemy with the ball; bound to the nearest enemy), all the time rather than only while an
# enemy is seen with the ball: it stands between that enemy and the goal before the enemy
# has the ball, and an enemy it does not know of is looked for (it faces the enemy goal). No
# avoid collision: the defender's job is to stand in the way and hold its ground, and the
# analytical stop took the push out of the block (a dribbler walked it back into its goal).
controller: arbiter
behaviors:
  defend: {name: defend_object, casebase: casebases/defend_object.csv, bind: {object1: own_goal, object2: nearest_opponent}}
layers:
  - parallel:
      - {behavior: defend}
avoid_collision: {enabled: false}
# Sightings of the enemy within 0.5 m are one robot (a walking attacker seen again 0.3 m on
# was a second, stale opponent for 2 s). Its legs' odometry is trusted less than the walkers'
# (pushing against an attacker, the legs walk and the body stands still).
world_model: {opponent_forget_s: 2.0, opponent_merge_m: 0.5}
localization: {odom_trans_sigma_per_m: 0.5}
