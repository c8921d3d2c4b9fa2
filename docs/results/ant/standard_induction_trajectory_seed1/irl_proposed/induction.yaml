# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qy*torso_wz*hip_1_vel, gap: -121.5458303, expert_mean: 0.02991208141, learner_mean: 2.289971898, expert_std: 0.01859430152}
  - {iteration: 10, term: torso_qy*hip_1_vel^2, gap: 103.1635812, expert_mean: -0.1799608154, learner_mean: -6.0564915, expert_std: 0.05696322883}
  - {iteration: 15, term: torso_qw*hip_2*ankle_4, gap: 63.14389434, expert_mean: -5.832280867, learner_mean: -150.0204859, expert_std: 2.283486101}
  - {iteration: 15, term: torso_qw*ankle_1*hip_2, gap: 49.63115189, expert_mean: -9.072109976, learner_mean: -144.1404104, expert_std: 2.721441982}
  - {iteration: 20, term: torso_qz*hip_2*ankle_4, gap: 60.62482578, expert_mean: 1.941889898, learner_mean: -119.8518617, expert_std: 2.008974871}
  - {iteration: 20, term: torso_qz^2*hip_4, gap: -58.37992925, expert_mean: 5.219149817, learner_mean: 113.14459, expert_std: 1.848673706}
  - {iteration: 25, term: torso_qz*ankle_2_vel^2, gap: 60.98402905, expert_mean: -0.1220464297, learner_mean: -4.667292746, expert_std: 0.07453174852}
  - {iteration: 25, term: ankle_3*torso_wz*hip_1_vel, gap: -52.36075329, expert_mean: 0.2282924372, learner_mean: 4.687565723, expert_std: 0.08516442195}
