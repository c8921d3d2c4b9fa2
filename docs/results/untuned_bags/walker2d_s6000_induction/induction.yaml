# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 16
terms: 24
induced:
  - {iteration: 10, term: leg_left_joint*rootx_vel, gap: -4.922120796, expert_mean: -0.01814775612, learner_mean: 7.400222316e-05, expert_std: 0.02378633294}
  - {iteration: 10, term: leg_left_joint*foot_left_joint, gap: 1.433512079, expert_mean: 0.01933496056, learner_mean: -0.001812654495, expert_std: 0.04276086898}
  - {iteration: 15, term: thigh_left_joint^2*rootx_vel, gap: 7.047149355, expert_mean: 0.002321557608, learner_mean: -0.0001494602029, expert_std: 0.003429888416}
  - {iteration: 15, term: thigh_left_joint^2, gap: 3.130749319, expert_mean: 0.01456344936, learner_mean: 0.001809782019, expert_std: 0.02272214768}
  - {iteration: 20, term: thigh_left_joint*rootx_vel^2, gap: -2.675322367, expert_mean: -0.00204367547, learner_mean: -0.0002185753877, expert_std: 0.0033289844}
  - {iteration: 20, term: thigh_left_joint*rootx_vel*foot_joint_vel, gap: 2.169707085, expert_mean: 0.00477555272, learner_mean: 0.0001602460885, expert_std: 0.008662181103}
  - {iteration: 25, term: leg_left_joint*foot_left_joint*rootx_vel, gap: 2.171373247, expert_mean: 0.005975329545, learner_mean: 0.0005273955124, expert_std: 0.01206396197}
  - {iteration: 25, term: foot_left_joint^2*rootx_vel, gap: 1.895951796, expert_mean: 0.02527763624, learner_mean: -0.004910136831, expert_std: 0.02328161496}
