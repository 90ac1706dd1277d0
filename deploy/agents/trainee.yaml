# The robot being trained: it localises and stands still until a trainer (tacit-teleop)
# puts it in training mode, where it executes the trainer's commands.
controller: stopped
