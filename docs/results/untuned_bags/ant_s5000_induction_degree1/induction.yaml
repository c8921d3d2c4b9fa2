# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_vx, gap: 20.94658615, expert_mean: 0.3481937328, learner_mean: -0.0006400586071, expert_std: 0.1095358697}
  - {iteration: 10, term: hip_2, gap: -3.038580837, expert_mean: -0.05371859774, learner_mean: 0.4696687919, expert_std: 0.4378843336}
  - {iteration: 15, term: ankle_3, gap: 12.69855396, expert_mean: -0.2688811826, learner_mean: -0.5973264471, expert_std: 0.05926844167}
  - {iteration: 15, term: hip_4, gap: -10.20035955, expert_mean: 0.08411114822, learner_mean: 0.5145041387, expert_std: 0.421939039}
  - {iteration: 20, term: ankle_2, gap: 14.00903398, expert_mean: -0.272470717, learner_mean: -0.6112946441, expert_std: 0.05839767343}
  - {iteration: 20, term: torso_qx, gap: -7.543279324, expert_mean: -0.007966154867, learner_mean: 0.05801883553, expert_std: 0.08747520482}
  - {iteration: 25, term: ankle_1, gap: -9.12355872, expert_mean: 0.2933888527, learner_mean: 0.5997408499, expert_std: 0.08606995344}
  - {iteration: 30, term: torso_qz, gap: -6.999583143, expert_mean: -0.2523874649, learner_mean: 0.4870754216, expert_std: 0.09189760703}
