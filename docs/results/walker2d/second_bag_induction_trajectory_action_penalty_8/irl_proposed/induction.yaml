# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 16
terms: 24
induced:
  - {iteration: 10, term: foot_left_joint^2, gap: 28.59634635, expert_mean: 119.2729596, learner_mean: 0.01830341844, expert_std: 4.170275975}
  - {iteration: 10, term: foot_joint^2, gap: 16.90313294, expert_mean: 97.12015748, learner_mean: 0.4139566383, expert_std: 5.721199804}
  - {iteration: 15, term: thigh_joint_vel^2, gap: 13.35482913, expert_mean: 81.17752648, learner_mean: 4.503241089, expert_std: 5.741315342}
  - {iteration: 15, term: rootz*thigh_left_joint, gap: -10.52330789, expert_mean: -34.93121117, learner_mean: -2.963268858, expert_std: 3.037822578}
  - {iteration: 20, term: foot_left_joint_vel^2, gap: 8.134367576, expert_mean: 154.898146, learner_mean: 23.66981336, expert_std: 16.13257963}
  - {iteration: 20, term: thigh_left_joint_vel^2, gap: 7.658351727, expert_mean: 116.8910213, learner_mean: 27.85458347, expert_std: 11.62605754}
  - {iteration: 25, term: rootz^2*rooty, gap: 7.509703636, expert_mean: 2.348030157, learner_mean: -0.9375389601, expert_std: 0.4375098241}
  - {iteration: 25, term: foot_left_joint*foot_left_joint_vel, gap: -7.392462145, expert_mean: -26.27662366, learner_mean: -1.002956958, expert_std: 3.418842899}
