# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qx*hip_1_vel*ankle_2_vel, gap: 101.2648481, expert_mean: 0.001483056058, learner_mean: -0.9676862243, expert_std: 0.009570638757}
  - {iteration: 10, term: ankle_4*ankle_2_vel^2, gap: -90.58387147, expert_mean: 0.2179148199, learner_mean: 11.53650309, expert_std: 0.1249514741}
  - {iteration: 15, term: torso_qx*hip_1_vel*ankle_4_vel, gap: 35.9415971, expert_mean: 0.002164021689, learner_mean: -0.3345882825, expert_std: 0.009369430724}
  - {iteration: 15, term: ankle_3*torso_wz*hip_1_vel, gap: -31.65065986, expert_mean: 0.2282924372, learner_mean: 2.923802588, expert_std: 0.08516442195}
  - {iteration: 20, term: torso_qz*hip_2*ankle_4, gap: 39.03653009, expert_mean: 1.941889898, learner_mean: -76.4815181, expert_std: 2.008974871}
  - {iteration: 20, term: torso_qz^2*hip_2, gap: 37.856148, expert_mean: -4.616598742, learner_mean: -84.04582734, expert_std: 2.098185706}
  - {iteration: 25, term: hip_4*ankle_4^2, gap: -45.66793489, expert_mean: 1.053876551, learner_mean: 134.1029926, expert_std: 2.913403385}
  - {iteration: 25, term: torso_qz*hip_4*ankle_4, gap: 42.06712173, expert_mean: -2.88050273, learner_mean: -87.66916543, expert_std: 2.015556549}
