# PLACEHOLDER attacker: an analytical get-ball-and-score controller that closes the loop
# until the learnt CBR behaviours and the arbiter replace it.
controller: placeholder_attacker
localization:
  num_particles: 1000
world_model:
  ball_forget_s: 4.0
  teammate_timeout_s: 1.0
