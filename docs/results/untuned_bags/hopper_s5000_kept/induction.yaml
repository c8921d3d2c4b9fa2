# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: thigh_joint*foot_joint_vel^2, gap: -7.634589269, expert_mean: -0.0342210912, learner_mean: -0.002282246288, expert_std: 0.03611962249}
  - {iteration: 10, term: thigh_joint*rootx_vel, gap: -4.221433076, expert_mean: -0.06591609697, learner_mean: -0.007962743358, expert_std: 0.0347371963}
  - {iteration: 15, term: thigh_joint^2, gap: 4.148985516, expert_mean: 0.04587027505, learner_mean: 0.006560267351, expert_std: 0.03861166402}
  - {iteration: 15, term: thigh_joint^3, gap: -5.039837171, expert_mean: -0.0118379185, learner_mean: -0.0008425446831, expert_std: 0.0204210978}
  - {iteration: 20, term: rooty^2*thigh_joint, gap: -3.495777652, expert_mean: -0.004280231666, learner_mean: -0.0006241685328, expert_std: 0.008526134178}
  - {iteration: 20, term: thigh_joint^2*leg_joint, gap: -2.591109643, expert_mean: -0.001335758246, learner_mean: -0.0001497967915, expert_std: 0.004577040795}
  - {iteration: 25, term: rootz*rootx_vel^2, gap: 9.954313525, expert_mean: 0.05680534035, learner_mean: 0.006585371576, expert_std: 0.02334887544}
  - {iteration: 25, term: rootz*thigh_joint*rootx_vel, gap: -6.922244711, expert_mean: -0.03634826757, learner_mean: -0.003822434391, expert_std: 0.01660978701}
