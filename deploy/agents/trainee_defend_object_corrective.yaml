# defend_object's trainee in the corrective rounds of its training (deploy/tacit train,
# scenarios/train_defend_object_corrective.yaml): it drives with the case-base learnt so far,
# as agents/learnt_defend_object.yaml does, while the scripted trainer watches. Every
# training sample records the trainer's command on the state the robot is in; the trainer's
# command drives once it differs from the robot's own by more than `takeover` on an axis.
# So the log holds the trainer's answers on the states the learnt defender gets itself into,
# which pure demonstration never shows (behaviour cloning's compounding error).
controller: learnt_behavior
behavior:
  name: defend_object
  casebase: casebases/defend_object.csv
  bind: {object1: own_goal, object2: nearest_opponent}
corrective_training: {takeover: 0.3}
expect_trainer: true
# As agents/trainee_defend_object.yaml and learnt_defend_object.yaml.
localization: {odom_slip_fraction: 0.8, odom_slip_min_scale: -1.0, odom_slip_contact_m: 0.4}
