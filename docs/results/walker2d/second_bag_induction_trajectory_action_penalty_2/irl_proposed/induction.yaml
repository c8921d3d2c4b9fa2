# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 16
terms: 24
induced:
  - {iteration: 10, term: foot_left_joint^2, gap: 28.03769672, expert_mean: 119.2729596, learner_mean: 2.348026555, expert_std: 4.170275975}
  - {iteration: 10, term: foot_joint^2, gap: 16.08126722, expert_mean: 97.12015748, learner_mean: 5.1160146, expert_std: 5.721199804}
  - {iteration: 15, term: thigh_joint_vel^2, gap: 9.599708814, expert_mean: 81.17752648, learner_mean: 26.06257099, expert_std: 5.741315342}
  - {iteration: 15, term: rootz*thigh_left_joint, gap: -9.403817513, expert_mean: -34.93121117, learner_mean: -6.364082003, expert_std: 3.037822578}
  - {iteration: 20, term: thigh_left_joint_vel^2, gap: 7.899381811, expert_mean: 116.8910213, learner_mean: 25.05235385, expert_std: 11.62605754}
  - {iteration: 20, term: foot_left_joint_vel^2, gap: 7.807956039, expert_mean: 154.898146, learner_mean: 28.93567347, expert_std: 16.13257963}
  - {iteration: 25, term: rootz^2*rooty, gap: 7.414690305, expert_mean: 2.348030157, learner_mean: -0.8959696944, expert_std: 0.4375098241}
  - {iteration: 25, term: rooty*foot_joint*foot_joint_vel, gap: -7.364724223, expert_mean: -0.4098534282, learner_mean: 0.2148318754, expert_std: 0.08482127566}
