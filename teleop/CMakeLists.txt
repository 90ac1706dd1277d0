# The joystick participant and training recorder arrive with the learning issue.
