# The robot being trained: it localises and stands still until a trainer (tacit-teleop)
# puts it in training mode, where it executes the trainer's commands.
controller: stopped
# In lockstep, answer no tick before the scripted trainer's command for it (up to 10 s), so a
# seeded training run is the same run on a loaded machine too.
expect_trainer: true
