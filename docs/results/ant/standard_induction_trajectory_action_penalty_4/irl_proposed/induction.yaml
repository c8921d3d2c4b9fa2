# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: hip_1*ankle_3*ankle_2_vel, gap: 63.68229026, expert_mean: 0.08667833052, learner_mean: -3.008445266, expert_std: 0.04860257984}
  - {iteration: 10, term: hip_1*ankle_1*ankle_2_vel, gap: -51.11225066, expert_mean: -0.08357744528, learner_mean: 2.926481748, expert_std: 0.05889114945}
  - {iteration: 15, term: torso_qz*ankle_2_vel^2, gap: 59.98052733, expert_mean: -0.1220464297, learner_mean: -4.592500009, expert_std: 0.07453174852}
  - {iteration: 15, term: torso_qz*ankle_1*hip_2, gap: 46.17376027, expert_mean: 2.972377717, learner_mean: -102.7453011, expert_std: 2.289561825}
  - {iteration: 20, term: ankle_4*ankle_2_vel^2, gap: -40.36676173, expert_mean: 0.2179148199, learner_mean: 5.261801202, expert_std: 0.1249514741}
  - {iteration: 20, term: ankle_3*ankle_2_vel^2, gap: 34.44658168, expert_mean: -0.2007943159, learner_mean: -5.528168049, expert_std: 0.1546560928}
  - {iteration: 25, term: torso_qw*hip_4*ankle_4, gap: -64.38660235, expert_mean: 10.2666933, learner_mean: 184.0284158, expert_std: 2.698724831}
  - {iteration: 25, term: hip_4*ankle_4^2, gap: -64.08026149, expert_mean: 1.053876551, learner_mean: 187.7455273, expert_std: 2.913403385}
