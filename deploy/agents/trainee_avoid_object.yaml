# The robot being trained for avoid_object (deploy/scenarios/train_avoid_object.yaml): the
# trainee of agents/trainee.yaml, remembering a robot it has passed as long as the learnt
# avoid_object agent does (agents/learnt_avoid_object.yaml), so the case-base covers what
# that agent will see: an obstacle beside and behind it, out of the camera's view.
controller: stopped
expect_trainer: true
world_model: {opponent_forget_s: 4.0}
