# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qz^2*hip_4, gap: -52.7870738, expert_mean: 4.688624926, learner_mean: 95.23756876, expert_std: 1.715362063}
  - {iteration: 10, term: torso_qz^2*hip_2, gap: -50.11952895, expert_mean: -4.013655415, learner_mean: 95.75229037, expert_std: 1.990560324}
  - {iteration: 15, term: torso_qw*torso_qz*hip_2, gap: 20.55453017, expert_mean: 8.907742857, learner_mean: -59.34522192, expert_std: 3.320580146}
  - {iteration: 15, term: torso_qz^2*hip_3, gap: 16.06961285, expert_mean: 19.39010953, learner_mean: -68.48052045, expert_std: 5.468123646}
  - {iteration: 20, term: torso_qz*hip_2*hip_3, gap: -32.0771278, expert_mean: -5.037364199, learner_mean: 94.35507327, expert_std: 3.098545421}
  - {iteration: 20, term: torso_qz*hip_2*ankle_2, gap: -30.430704, expert_mean: -3.33580345, learner_mean: 119.4057636, expert_std: 4.033477736}
  - {iteration: 25, term: torso_qz^2*ankle_2, gap: 52.35702731, expert_mean: -16.88910716, learner_mean: -263.8985332, expert_std: 4.717789355}
  - {iteration: 25, term: torso_qz^3, gap: 48.39208253, expert_mean: -18.71437841, learner_mean: -312.9773547, expert_std: 6.080808283}
