# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qw^2*torso_vx, gap: 31.07079378, expert_mean: 0.1344111643, learner_mean: -0.0002023208613, expert_std: 0.04332476543}
  - {iteration: 10, term: torso_qw*torso_vx, gap: 30.36814866, expert_mean: 0.2161502885, learner_mean: 0.0009685447864, expert_std: 0.06840290798}
  - {iteration: 15, term: ankle_4*torso_vx, gap: 24.04851955, expert_mean: 0.1051196706, learner_mean: 0.0003639482186, expert_std: 0.04356015437}
  - {iteration: 15, term: torso_qw*torso_qz*torso_vx, gap: -23.10985522, expert_mean: -0.05623746062, learner_mean: 6.981926967e-06, expert_std: 0.0243378602}
  - {iteration: 20, term: hip_1*torso_vx, gap: 27.29775994, expert_mean: 0.1775461423, learner_mean: 0.002287161703, expert_std: 0.06376825725}
  - {iteration: 20, term: torso_vx, gap: 26.41538134, expert_mean: 0.3481937328, learner_mean: 0.00464489368, expert_std: 0.1095358697}
  - {iteration: 25, term: torso_qz*torso_vx, gap: -22.02785384, expert_mean: -0.09159745135, learner_mean: 0.0002804289299, expert_std: 0.04170986469}
  - {iteration: 25, term: torso_z*torso_qz*torso_vx, gap: -21.6330318, expert_mean: -0.03447366312, learner_mean: 0.000119965881, expert_std: 0.01599111457}
