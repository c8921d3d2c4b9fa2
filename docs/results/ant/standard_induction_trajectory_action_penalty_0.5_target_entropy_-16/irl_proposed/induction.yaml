# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qy*hip_1_vel^2, gap: 207.5283442, expert_mean: -0.1799608154, learner_mean: -12.00144537, expert_std: 0.05696322883}
  - {iteration: 10, term: torso_qx*ankle_2_vel*hip_3_vel, gap: -198.0439754, expert_mean: 0.001297071288, learner_mean: 2.035379954, expert_std: 0.01027086474}
  - {iteration: 15, term: torso_qz*hip_2*ankle_4, gap: -32.18135132, expert_mean: 1.941889898, learner_mean: 66.59341602, expert_std: 2.008974871}
  - {iteration: 15, term: torso_qz^2*hip_4, gap: -31.66137997, expert_mean: 5.219149817, learner_mean: 63.75071047, expert_std: 1.848673706}
  - {iteration: 20, term: torso_qx*hip_3_vel*ankle_4_vel, gap: -40.78357373, expert_mean: -0.01010475947, learner_mean: 0.4537548562, expert_std: 0.01137368733}
  - {iteration: 20, term: torso_qz*hip_4*ankle_4, gap: -38.6445398, expert_mean: -2.88050273, learner_mean: 75.00975255, expert_std: 2.015556549}
  - {iteration: 25, term: torso_qw*hip_4*ankle_4, gap: 40.03692164, expert_mean: 10.2666933, learner_mean: -97.78194128, expert_std: 2.698724831}
  - {iteration: 25, term: torso_qw*hip_2*ankle_4, gap: 38.2763036, expert_mean: -5.832280867, learner_mean: -93.23568813, expert_std: 2.283486101}
