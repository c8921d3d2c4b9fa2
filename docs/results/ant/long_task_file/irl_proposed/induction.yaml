# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qz*ankle_2_vel^2, gap: 35.40346484, expert_mean: -0.1220464297, learner_mean: -2.760728568, expert_std: 0.07453174852}
  - {iteration: 10, term: ankle_4*ankle_2_vel^2, gap: -32.97203181, expert_mean: 0.2179148199, learner_mean: 4.337818798, expert_std: 0.1249514741}
  - {iteration: 15, term: torso_qw*hip_2*ankle_4, gap: 79.29847822, expert_mean: -5.832280867, learner_mean: -186.9092537, expert_std: 2.283486101}
  - {iteration: 15, term: torso_qw*hip_4*ankle_4, gap: -71.18533905, expert_mean: 10.2666933, learner_mean: 202.3763354, expert_std: 2.698724831}
  - {iteration: 20, term: hip_4*ankle_4^2, gap: 64.43941145, expert_mean: 1.053876551, learner_mean: -186.6841229, expert_std: 2.913403385}
  - {iteration: 20, term: torso_qw*ankle_3*hip_4, gap: -59.68652192, expert_mean: -14.16912879, learner_mean: 192.7852075, expert_std: 3.467354599}
  - {iteration: 25, term: torso_qw*ankle_2*hip_4, gap: 31.01355189, expert_mean: -15.31072886, learner_mean: -131.2711921, expert_std: 3.739025561}
  - {iteration: 25, term: hip_2*ankle_4^2, gap: 27.24750316, expert_mean: 1.437104129, learner_mean: -91.86430847, expert_std: 3.424218802}
