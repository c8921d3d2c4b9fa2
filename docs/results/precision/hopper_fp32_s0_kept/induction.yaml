# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 19
induced:
  - {iteration: 10, term: thigh_joint*rootx_vel, gap: -10.95345731, expert_mean: -0.06534276576, learner_mean: -0.004177893267, expert_std: 0.03276832021}
  - {iteration: 10, term: thigh_joint^2, gap: 7.459578396, expert_mean: 0.04794105242, learner_mean: 0.00406827992, expert_std: 0.0381280547}
  - {iteration: 15, term: rootz^2*thigh_joint, gap: -1.535132535, expert_mean: -0.06474437033, learner_mean: -0.03406124339, expert_std: 0.02309534558}
  - {iteration: 15, term: rootz*thigh_joint*rootx_vel, gap: -1.379367575, expert_mean: -0.03613214754, learner_mean: -0.01444146301, expert_std: 0.01598083558}
  - {iteration: 25, term: foot_joint^2*rootx_vel, gap: 2.161502194, expert_mean: 0.05113688568, learner_mean: 0.01640350653, expert_std: 0.04126401497}
  - {iteration: 25, term: foot_joint*rootx_vel*rootz_vel, gap: -2.074549016, expert_mean: -0.01752607475, learner_mean: -0.004006167979, expert_std: 0.01822645763}
  - {iteration: 55, term: thigh_joint, gap: -1.244026784, expert_mean: -0.2067694728, learner_mean: -0.1087870072, expert_std: 0.07202386788}
