# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_vx, gap: 20.94658615, expert_mean: 0.3481937328, learner_mean: -0.0006400586071, expert_std: 0.1095358697}
  - {iteration: 10, term: hip_1*torso_vx, gap: 23.31470616, expert_mean: 0.1775461423, learner_mean: 0.0004994553741, expert_std: 0.06376825725}
  - {iteration: 15, term: ankle_4*torso_vx, gap: 24.05324911, expert_mean: 0.1051196706, learner_mean: 0.000343346199, expert_std: 0.04356015437}
  - {iteration: 15, term: torso_qz*torso_vx, gap: -21.98057805, expert_mean: -0.09159745135, learner_mean: 8.324226263e-05, expert_std: 0.04170986469}
  - {iteration: 20, term: ankle_1*torso_vx, gap: 25.98456204, expert_mean: 0.1004436748, learner_mean: 0.000684976925, expert_std: 0.0383915256}
  - {iteration: 20, term: hip_1*ankle_1*torso_vx, gap: 23.6289448, expert_mean: 0.05113235432, learner_mean: 0.0003837582315, expert_std: 0.02147730105}
  - {iteration: 25, term: hip_3^2*torso_vx, gap: 12.74956215, expert_mean: 0.06945048353, learner_mean: 0.001029646276, expert_std: 0.04454726382}
  - {iteration: 25, term: hip_3*torso_vx, gap: 11.36648714, expert_mean: 0.1241507584, learner_mean: 0.0001084248786, expert_std: 0.1056022238}
