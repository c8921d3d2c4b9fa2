# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qz^2*hip_2, gap: 56.65952318, expert_mean: -4.616598742, learner_mean: -123.4988004, expert_std: 2.098185706}
  - {iteration: 10, term: ankle_4*ankle_2_vel^2, gap: -54.24767247, expert_mean: 0.2179148199, learner_mean: 6.996241462, expert_std: 0.1249514741}
  - {iteration: 15, term: torso_qz*ankle_2*ankle_4, gap: 42.31024765, expert_mean: 19.56697071, learner_mean: -161.446064, expert_std: 4.27823151}
  - {iteration: 15, term: torso_qz*ankle_3*ankle_4, gap: 42.25508466, expert_mean: 18.73060416, learner_mean: -154.8622263, expert_std: 4.108211637}
  - {iteration: 20, term: ankle_1^2*hip_4, gap: -24.95911827, expert_mean: 0.81485954, learner_mean: 88.68810098, expert_std: 3.520686928}
  - {iteration: 20, term: ankle_1^2*hip_2, gap: 22.21732435, expert_mean: -2.022166627, learner_mean: -95.86908938, expert_std: 4.224042521}
  - {iteration: 25, term: torso_qz*hip_4*ankle_4, gap: -43.88453852, expert_mean: -2.88050273, learner_mean: 85.57126628, expert_std: 2.015556549}
  - {iteration: 25, term: ankle_3*ankle_4^2, gap: 34.34110738, expert_mean: -23.18244172, learner_mean: -213.8411459, expert_std: 5.55190903}
