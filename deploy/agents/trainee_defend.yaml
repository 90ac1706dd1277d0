# The robot being trained in defend object (deploy/scenarios/train_defend_object.yaml): as
# agents/trainee.yaml, with the world model of the defenders that use the case-base
# (agents/test2_defender.yaml, agents/learnt_defend_object.yaml), so the case-base covers what
# they will perceive.
controller: stopped
expect_trainer: true
world_model: {opponent_forget_s: 2.0, opponent_merge_m: 0.5}
