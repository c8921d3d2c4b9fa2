# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qz*hip_1_vel*ankle_2_vel, gap: -56.86971447, expert_mean: 0.004318081261, learner_mean: 1.060834162, expert_std: 0.0185778334}
  - {iteration: 10, term: torso_qz*ankle_2_vel*ankle_3_vel, gap: 55.01374472, expert_mean: -0.0003816929442, learner_mean: -0.5803025798, expert_std: 0.01054138179}
  - {iteration: 15, term: torso_qw*hip_2*ankle_4, gap: 81.44898871, expert_mean: -5.832280867, learner_mean: -191.8199145, expert_std: 2.283486101}
  - {iteration: 15, term: torso_qw*hip_4*ankle_4, gap: -69.31356503, expert_mean: 10.2666933, learner_mean: 197.3249323, expert_std: 2.698724831}
  - {iteration: 20, term: hip_4*ankle_4^2, gap: 62.10380914, expert_mean: 1.053876551, learner_mean: -179.8795712, expert_std: 2.913403385}
  - {iteration: 20, term: torso_qw*ankle_3*hip_4, gap: -53.49080688, expert_mean: -14.16912879, learner_mean: 171.3024664, expert_std: 3.467354599}
  - {iteration: 25, term: torso_qw*hip_2*ankle_3, gap: -50.84277952, expert_mean: 10.39400874, learner_mean: 173.2780433, expert_std: 3.20368076}
  - {iteration: 25, term: hip_2*ankle_4^2, gap: 47.10823801, expert_mean: 1.437104129, learner_mean: -159.8718102, expert_std: 3.424218802}
