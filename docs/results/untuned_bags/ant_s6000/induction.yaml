# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qz*ankle_2_vel^2, gap: -33.08946029, expert_mean: -0.1063425998, learner_mean: 2.704954813, expert_std: 0.08496050973}
  - {iteration: 10, term: torso_qz*hip_1_vel*ankle_2_vel, gap: -27.12242318, expert_mean: 0.006937065918, learner_mean: 0.469889886, expert_std: 0.01706900659}
  - {iteration: 15, term: torso_qz^2*hip_4, gap: -83.69906479, expert_mean: 5.746806799, learner_mean: 149.7600342, expert_std: 1.720607366}
  - {iteration: 15, term: torso_qz^2*hip_2, gap: 79.97171475, expert_mean: -4.964928091, learner_mean: -153.1088443, expert_std: 1.852453917}
  - {iteration: 20, term: torso_qz*hip_4*ankle_4, gap: 50.27758519, expert_mean: -2.8944695, learner_mean: -131.6753087, expert_std: 2.561396669}
  - {iteration: 20, term: torso_qz*hip_3*hip_4, gap: 50.09945058, expert_mean: 3.203850033, learner_mean: -140.067775, expert_std: 2.859744436}
  - {iteration: 25, term: torso_qz*hip_2*hip_3, gap: -27.81799809, expert_mean: -5.353548505, learner_mean: 76.31370031, expert_std: 2.935770164}
  - {iteration: 25, term: torso_qz*hip_4, gap: -24.43155555, expert_mean: -19.5106233, learner_mean: 161.2565881, expert_std: 7.398923534}
