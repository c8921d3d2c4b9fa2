# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 16
terms: 24
induced:
  - {iteration: 10, term: foot_left_joint^2, gap: 25.35378013, expert_mean: 119.2729596, learner_mean: 13.54069943, expert_std: 4.170275975}
  - {iteration: 10, term: foot_joint^2, gap: 13.78460283, expert_mean: 97.12015748, learner_mean: 18.25569045, expert_std: 5.721199804}
  - {iteration: 15, term: rootz*thigh_left_joint, gap: -10.18084156, expert_mean: -34.93121117, learner_mean: -4.003620801, expert_std: 3.037822578}
  - {iteration: 15, term: thigh_joint_vel^2, gap: 9.021779034, expert_mean: 81.17752648, learner_mean: 29.3806481, expert_std: 5.741315342}
  - {iteration: 20, term: thigh_left_joint_vel^2, gap: 7.990707975, expert_mean: 116.8910213, learner_mean: 23.99059061, expert_std: 11.62605754}
  - {iteration: 20, term: foot_left_joint_vel^2, gap: 7.763381641, expert_mean: 154.898146, learner_mean: 29.65477349, expert_std: 16.13257963}
  - {iteration: 25, term: foot_left_joint*foot_left_joint_vel, gap: -6.893975368, expert_mean: -26.27662366, learner_mean: -2.707204933, expert_std: 3.418842899}
  - {iteration: 25, term: thigh_left_joint*rooty_vel*thigh_joint_vel, gap: -6.788845536, expert_mean: -9.130311222, learner_mean: -1.472564908, expert_std: 1.127989475}
