# The robot being trained in defend object (deploy/scenarios/train_defend_object.yaml): as
# agents/trainee.yaml, but it forgets an unseen ball after 1 s, as the defenders that use the
# case-base do (agents/test2_defender.yaml, agents/learnt_defend_object.yaml), so no training
# record pairs a stale ball with the trainer's move for where the ball really is.
controller: stopped
expect_trainer: true
world_model: {ball_forget_s: 1.0}
