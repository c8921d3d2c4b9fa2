# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: leg_joint^3, gap: 44.58646468, expert_mean: -0.4605144265, learner_mean: -8.583377, expert_std: 0.1821822526}
  - {iteration: 10, term: leg_joint^2*foot_joint, gap: 30.10635705, expert_mean: -0.8584056808, learner_mean: -7.390688311, expert_std: 0.2169735322}
  - {iteration: 15, term: leg_joint^2, gap: -38.53340475, expert_mean: 3.361544902, learner_mean: 30.12919153, expert_std: 0.6946608222}
  - {iteration: 15, term: rootz*leg_joint^2, gap: -32.14952245, expert_mean: 1.824569475, learner_mean: 13.84556795, expert_std: 0.3739090835}
  - {iteration: 20, term: leg_joint^2*thigh_joint_vel, gap: 22.95949826, expert_mean: 0.04596739709, learner_mean: -2.223119821, expert_std: 0.09883000021}
  - {iteration: 20, term: leg_joint^2*rootz_vel, gap: 14.20639351, expert_mean: 0.2371206557, learner_mean: -2.680502419, expert_std: 0.2053739447}
  - {iteration: 25, term: rooty*leg_joint^2, gap: -14.19633586, expert_mean: -0.1806283817, learner_mean: 1.144117583, expert_std: 0.09331604838}
  - {iteration: 25, term: leg_joint*foot_joint, gap: 13.3750288, expert_mean: 5.59742998, learner_mean: -12.12434201, expert_std: 1.324989446}
