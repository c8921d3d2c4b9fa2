# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qw*hip_4*ankle_4, gap: 68.10780707, expert_mean: 10.2666933, learner_mean: -173.5375368, expert_std: 2.698724831}
  - {iteration: 10, term: torso_qw*hip_2*ankle_4, gap: 56.46937452, expert_mean: -5.832280867, learner_mean: -134.7793127, expert_std: 2.283486101}
  - {iteration: 15, term: torso_qz*ankle_2_vel*ankle_3_vel, gap: -58.11750404, expert_mean: -0.0003816929442, learner_mean: 0.6122571059, expert_std: 0.01054138179}
  - {iteration: 15, term: torso_qz*ankle_2_vel^2, gap: 40.48080393, expert_mean: -0.1220464297, learner_mean: -3.139151528, expert_std: 0.07453174852}
  - {iteration: 20, term: hip_2*ankle_4*ankle_2_vel, gap: -49.40713645, expert_mean: 0.01356272729, learner_mean: 4.452813681, expert_std: 0.08985039961}
  - {iteration: 20, term: hip_2*ankle_3*ankle_2_vel, gap: 46.52223998, expert_mean: -0.03635415149, learner_mean: -4.425569722, expert_std: 0.09434660867}
  - {iteration: 25, term: ankle_2_vel^3, gap: 7.872028963, expert_mean: -0.08156962497, learner_mean: -0.5674685557, expert_std: 0.0617247387}
  - {iteration: 25, term: ankle_1_vel*ankle_2_vel^2, gap: -7.678401984, expert_mean: 0.1103809728, learner_mean: 0.4792111418, expert_std: 0.04803475643}
