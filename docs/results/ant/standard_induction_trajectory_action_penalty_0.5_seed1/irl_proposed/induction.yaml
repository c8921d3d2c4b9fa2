# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qy*hip_1_vel*ankle_2_vel, gap: 108.6579328, expert_mean: -0.001561513595, learner_mean: -1.023293242, expert_std: 0.009403194983}
  - {iteration: 10, term: torso_qx*hip_1_vel^2, gap: -106.1128383, expert_mean: 0.01112900459, learner_mean: 4.315494848, expert_std: 0.04056404399}
  - {iteration: 15, term: ankle_4*ankle_2_vel^2, gap: -100.0386007, expert_mean: 0.2179148199, learner_mean: 12.71788544, expert_std: 0.1249514741}
  - {iteration: 15, term: ankle_3*ankle_2_vel^2, gap: 88.90173192, expert_mean: -0.2007943159, learner_mean: -13.94998882, expert_std: 0.1546560928}
  - {iteration: 20, term: torso_qz*hip_1_vel*ankle_2_vel, gap: -48.78420154, expert_mean: 0.004318081261, learner_mean: 0.9106228503, expert_std: 0.0185778334}
  - {iteration: 20, term: ankle_3*hip_1_vel*ankle_2_vel, gap: -36.74587266, expert_mean: 0.02949637693, learner_mean: 0.9381818952, expert_std: 0.02472891382}
  - {iteration: 25, term: torso_qw*hip_2*ankle_4, gap: -71.95494756, expert_mean: -5.832280867, learner_mean: 158.4758418, expert_std: 2.283486101}
  - {iteration: 25, term: torso_qw*hip_2*ankle_3, gap: 51.66935922, expert_mean: 10.39400874, learner_mean: -155.1381233, expert_std: 3.20368076}
