# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: leg_joint*foot_joint, gap: 6.447476934, expert_mean: 5.042327709, learner_mean: -2.639712443, expert_std: 1.191480052}
  - {iteration: 10, term: foot_joint*rooty_vel*foot_joint_vel, gap: -6.323671133, expert_mean: -3.282394665, learner_mean: 0.9472408904, expert_std: 0.6688576092}
  - {iteration: 15, term: leg_joint^3, gap: 56.04605258, expert_mean: -0.3149589542, learner_mean: -8.157483968, expert_std: 0.1399300156}
  - {iteration: 15, term: rootz*leg_joint^2, gap: -49.63238477, expert_mean: 1.435426965, learner_mean: 15.03149801, expert_std: 0.2739354781}
  - {iteration: 20, term: leg_joint^2*foot_joint, gap: -18.39966119, expert_mean: -0.6685990592, learner_mean: 2.836525158, expert_std: 0.1904993891}
  - {iteration: 20, term: rootz*leg_joint*foot_joint, gap: 18.14383351, expert_mean: 3.240801107, learner_mean: -10.53797065, expert_std: 0.7594189918}
  - {iteration: 25, term: leg_joint*foot_joint*rootx_vel, gap: 7.661678645, expert_mean: 1.726607044, learner_mean: -1.048995026, expert_std: 0.3622707501}
  - {iteration: 25, term: thigh_joint^2, gap: 6.947010645, expert_mean: 42.40413077, learner_mean: 8.614171198, expert_std: 4.863956787}
