# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qw*hip_2*ankle_4, gap: 87.38225801, expert_mean: -5.832280867, learner_mean: -205.3684525, expert_std: 2.283486101}
  - {iteration: 10, term: torso_qw*hip_4*ankle_4, gap: -71.61281968, expert_mean: 10.2666933, learner_mean: 203.529988, expert_std: 2.698724831}
  - {iteration: 15, term: ankle_4*ankle_2_vel^2, gap: -101.6185058, expert_mean: 0.2179148199, learner_mean: 12.91529692, expert_std: 0.1249514741}
  - {iteration: 15, term: ankle_2*ankle_2_vel^2, gap: 71.92998894, expert_mean: -0.2205738192, learner_mean: -10.53299247, expert_std: 0.1433674439}
  - {iteration: 20, term: torso_qy*torso_wz*hip_1_vel, gap: -44.45841359, expert_mean: 0.02991208141, learner_mean: 0.8565852288, expert_std: 0.01859430152}
  - {iteration: 20, term: torso_qy*hip_1_vel^2, gap: 34.57852518, expert_mean: -0.1799608154, learner_mean: -2.149665258, expert_std: 0.05696322883}
  - {iteration: 25, term: torso_qz^2*hip_2, gap: 30.54535547, expert_mean: -4.616598742, learner_mean: -68.70642696, expert_std: 2.098185706}
  - {iteration: 25, term: torso_qz*ankle_2_vel^2, gap: -27.1569706, expert_mean: -0.1220464297, learner_mean: 1.902010073, expert_std: 0.07453174852}
