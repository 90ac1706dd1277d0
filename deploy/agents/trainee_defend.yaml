# The robot being trained in defend object (deploy/scenarios/train_defend_object.yaml): as
# agents/trainee.yaml, with the world model of the defenders that use the case-base
# (agents/test2_defender.yaml, agents/learnt_defend_object.yaml), so the case-base covers what
# they will perceive.
controller: stopped
expect_trainer: true
# Sightings of the enemy within 0.5 m are one robot (a walking attacker seen again 0.3 m on
# was a second, stale opponent for 2 s). Its legs' odometry is trusted less than the walkers'
# (pushing against an attacker, the legs walk and the body stands still).
world_model: {opponent_forget_s: 2.0, opponent_merge_m: 0.5}
localization: {odom_trans_sigma_per_m: 0.5}
