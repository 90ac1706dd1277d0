# PLACEHOLDER defender: stands between the ball and its own goal.
controller: placeholder_defender
localization:
  num_particles: 1000
