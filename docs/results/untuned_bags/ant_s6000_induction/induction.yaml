# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_z*torso_vx, gap: 11.887222, expert_mean: 0.1381885696, learner_mean: 0.001275542915, expert_std: 0.04265571013}
  - {iteration: 10, term: ankle_1*torso_vx, gap: 8.02604252, expert_mean: 0.1051179228, learner_mean: 0.001406085814, expert_std: 0.0369001502}
  - {iteration: 15, term: torso_qz*torso_vx, gap: -9.940240966, expert_mean: -0.101272304, learner_mean: -0.001246567854, expert_std: 0.04340874425}
  - {iteration: 15, term: ankle_1*torso_vx^2, gap: 20.86471935, expert_mean: 0.04083099958, learner_mean: 0.0002245315556, expert_std: 0.01946178491}
  - {iteration: 20, term: hip_1*torso_vx, gap: 12.62782801, expert_mean: 0.1851600713, learner_mean: 0.0006204275612, expert_std: 0.06103007081}
  - {iteration: 20, term: ankle_4*torso_vx, gap: 7.690105364, expert_mean: 0.1092739667, learner_mean: 0.001952737933, expert_std: 0.04187667067}
  - {iteration: 25, term: torso_qz*hip_1*torso_vx, gap: -14.88576433, expert_mean: -0.05122674093, learner_mean: -0.0001329540432, expert_std: 0.02399080026}
  - {iteration: 25, term: hip_3*torso_vx, gap: 10.42429288, expert_mean: 0.1292718475, learner_mean: -0.0001611224701, expert_std: 0.1083415818}
