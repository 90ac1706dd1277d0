# The robot being trained for defend_object (deploy/scenarios/train_defend_object.yaml): the
# trainee of agents/trainee.yaml, localising as the learnt defender does
# (agents/learnt_defend_object.yaml, test2_defender.yaml), so the case-base is recorded
# against the belief that defender will have.
controller: stopped
expect_trainer: true
# A defender spends its time pushing against the attacker (or being pushed back): its legs
# then report steps it does not make. While a robot is believed within 0.4 m (or a wall
# within 0.2 m), half the particles take only a random share of each
# step's odometry (backwards too), and the landmarks choose.
localization: {odom_slip_fraction: 0.5, odom_slip_min_scale: -1.0, odom_slip_contact_m: 0.4}
