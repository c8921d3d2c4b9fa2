# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qw*hip_2*ankle_4, gap: 70.92454863, expert_mean: -5.832280867, learner_mean: -167.7875019, expert_std: 2.283486101}
  - {iteration: 10, term: torso_qw*hip_2*ankle_3, gap: -48.73676954, expert_mean: 10.39400874, learner_mean: 166.5310596, expert_std: 3.20368076}
  - {iteration: 15, term: torso_qw*hip_4*ankle_4, gap: 60.73992535, expert_mean: 10.2666933, learner_mean: -153.6536514, expert_std: 2.698724831}
  - {iteration: 15, term: hip_4*ankle_4^2, gap: 52.92902438, expert_mean: 1.053876551, learner_mean: -153.1497222, expert_std: 2.913403385}
  - {iteration: 20, term: torso_qw*hip_2*ankle_2, gap: -60.00295135, expert_mean: 11.44076781, learner_mean: 216.9154118, expert_std: 3.424408956}
  - {iteration: 20, term: hip_2*ankle_4^2, gap: 55.8860457, expert_mean: 1.437104129, learner_mean: -189.9289443, expert_std: 3.424218802}
  - {iteration: 25, term: torso_qw*ankle_3*hip_4, gap: -49.53689876, expert_mean: -14.16912879, learner_mean: 157.5928649, expert_std: 3.467354599}
  - {iteration: 25, term: torso_qw*ankle_2*hip_4, gap: -48.50984213, expert_mean: -15.31072886, learner_mean: 166.0688108, expert_std: 3.739025561}
