# Test 2 (sec. IV), attackers R1 and R2: five conditional learnt behaviours.
#  i)   avoid object (nearest robot), taking control while a robot is in the way
#  ii)  move in parallel (nearest teammate) without the ball and not closest to it
#  iii) get object (ball) without the ball when closest to it (or searching for it, unseen)
#  iv)  go sideline when holding the ball
#  v)   get object (enemy goal) holding the ball within 1 m of the goal, weighted 10:1 over
#       go sideline so the robot turns in to the goal instead of into the corner; the goal is
#       bound as enemy_goal_open_side, the goal line's point in the middle of the wider gap the
#       keeper (the opponent within 0.5 m of the goal centre) leaves beside it: aimed at the
#       centre, the holder walks the ball into a keeper standing in the mouth and stalls there
# plus the analytical avoid collision (stop; holding the ball, pass to the nearest teammate;
# holding it against a wall, walk back off it turning as proposed: a ball pressed into a corner
# or beside a post otherwise stays there, the robot unable to turn).
# Holding the ball, the robot watches for opponents in a wider cone (ball_cone_rad 1.3 rad
# around its motion instead of 0.8): a defender closing in from the side, or one the holder is
# turning into, stops it before its body strips the ball off the holder's nose.
# Closest to a ball that an opponent is at (it holds it, or is about to: within contest_ball_m,
# 0.3 m, of it), the robot contests the ball: it does not stop for that opponent (avoid
# collision) nor steer round it (avoid object, off while contesting_ball) but walks on into the
# ball: a defender holding the ball otherwise stands with it until the timeout, the attacker
# stopped in front of it (10 of 30 failures of 100 episodes, seed 1, ended so).
# Contesting, it walks into that opponent only while the opponent stands behind its ball as the
# robot sees it (bearings within avoid collision's contest_cone_rad, 0.6 rad), or while walking
# on carries the ball into the goal mouth; otherwise it slides past the opponent's body to the
# ball. With true poses the attackers otherwise pushed a defender holding the ball beside its
# goal into the end wall until the timeout (19 / 25 of 200 probe episodes, seeds 1 / 2); with
# the cone the true-pose probe scores 0.78 / 0.79 instead of 0.725 / 0.705. With the attackers'
# own filter the eval is unchanged (200 ep, s1 / s2: detections 0.760 / 0.820 vs 0.750 / 0.810,
# camera 0.725 / 0.835 vs 0.735 / 0.795).
# Holding the ball within 0.6 m of the enemy goal, the robot does not step aside for the
# defender (avoid object) but pushes on to the goal: stepping aside there, avoid object, avoid
# collision and go sideline took turns in front of a keeper standing in the goal mouth.
# Holding the ball against a wall (wall_pass), the robot passes to its teammate if it can
# before backing off: a holder pinned at the post beside a keeper otherwise backs off and
# walks back into the post.
# Holding the ball and walking on with an opponent pressing on it (in the ball cone, nearer
# than contest_ball_m to the held ball) for blocked_pass_s (8 s) without a break, the holder
# takes the collision as imminent whatever the range between the centres: it turns to its
# teammate, backing off, and passes (committed). The paper's holder blocked by R3 passes to R1;
# a keeper standing sideways in the mouth with its nose on the ball is 0.35 m from the
# holder's centre, past the 0.32 m trigger, and with true poses held the holder on the post
# until the timeout (31 / 29 of 200 probe episodes, seeds 1 / 2). With true poses the probe
# scores 0.90 / 0.83 / 0.88 / 0.84 (seeds 1-4) instead of 0.78 / 0.79 / 0.765 / 0.77. With the
# attackers' own filter it never fires in the probe (the proposal there turns on and off the
# opponent): DDS 200 ep, s1 / s2, detections 0.760 / 0.820 (unchanged), camera 0.785 / 0.830
# (main 0.785 / 0.825): neutral.
# (avoid_collision's ball_reach_m, 0 here, makes a ball holder look further ahead: against a
# defender that goes for the ball 0.35 m helps, against this one it costs goals; see README.)
controller: arbiter
behaviors:
  avoid: {name: avoid_object, casebase: casebases/avoid_object.csv, bind: {object: nearest_robot}}
  parallel: {name: move_in_parallel, casebase: casebases/move_in_parallel.csv, bind: {object: nearest_teammate}}
  get_ball: {name: get_object, casebase: casebases/get_object.csv, bind: {object: ball}}
  sideline: {name: go_sideline, casebase: casebases/go_sideline.csv}
  get_goal: {name: get_object, casebase: casebases/get_object.csv, bind: {object: enemy_goal_open_side}}
layers:
  - override: {behavior: avoid, when: "obstacle_ahead(0.5) and not contesting_ball and not (has_ball and goal_within(0.6))"}
  - parallel:
      - {behavior: parallel, when: "not has_ball and ball_known and not closest_to_ball"}
      - {behavior: get_ball, when: "not has_ball and (closest_to_ball or not ball_known)"}
      - {behavior: sideline, when: "has_ball"}
      - {behavior: get_goal, when: "has_ball and goal_within(1.0)", weight: 10}
avoid_collision: {enabled: true, ball_cone_rad: 1.3, wall_clearance_m: 0.05, wall_back: 0.3, wall_pass: true, contest_cone_rad: 0.6, blocked_pass_s: 8}
contest_ball_m: 0.3
# Play goes on (localization.ball_in_play_weight): holding the ball, a particle that puts the
# ball at its nose in a goal or through a wall is impossible while the episode runs, and is
# weighed down to 0.05 (agents/localization particle_filter.hpp).
localization: {ball_in_play_weight: 0.05}
