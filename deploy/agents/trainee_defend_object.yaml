# The robot being trained for defend_object (deploy/scenarios/train_defend_object.yaml): the
# trainee of agents/trainee.yaml, localising as the learnt defender does
# (agents/learnt_defend_object.yaml, test2_defender.yaml), so the case-base is recorded
# against the belief that defender will have.
controller: stopped
expect_trainer: true
# A defender spends its time pushing against the attacker (or being pushed back): its legs
# then report steps it does not make. While a robot is believed within 0.4 m (or a wall
# within 0.2 m), 80 % of the particles take only a random share of each
# step's odometry (backwards too), and the landmarks choose. 80 % rather than half: the
# belief of a defender pushed into its goal mouth was 5.7 cm too far out on average (x > 0.9,
# trainer on the belief), 4.2 cm with 80 %; in-process (dagger_probe, training seeds 1-6,
# eval_defend_object 50 ep seeds 1-2, trainer holding the spot) defended 537 of 600 -> 583.
localization: {odom_slip_fraction: 0.8, odom_slip_min_scale: -1.0, odom_slip_contact_m: 0.4}
