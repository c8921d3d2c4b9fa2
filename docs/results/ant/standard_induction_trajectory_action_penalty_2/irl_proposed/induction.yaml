# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qz^2*hip_4, gap: 89.94710856, expert_mean: 5.219149817, learner_mean: -161.0637047, expert_std: 1.848673706}
  - {iteration: 10, term: torso_qz^2*hip_2, gap: 74.61079984, expert_mean: -4.616598742, learner_mean: -161.1639125, expert_std: 2.098185706}
  - {iteration: 15, term: torso_qz*hip_2*ankle_4, gap: 66.65445353, expert_mean: 1.941889898, learner_mean: -131.9652323, expert_std: 2.008974871}
  - {iteration: 15, term: torso_qz*ankle_1*hip_2, gap: 58.26703483, expert_mean: 2.972377717, learner_mean: -130.4336009, expert_std: 2.289561825}
  - {iteration: 20, term: torso_qz*ankle_2_vel^2, gap: 60.17750392, expert_mean: -0.1220464297, learner_mean: -4.607181018, expert_std: 0.07453174852}
  - {iteration: 20, term: ankle_4*ankle_2_vel^2, gap: -51.62192014, expert_mean: 0.2179148199, learner_mean: 6.668149837, expert_std: 0.1249514741}
  - {iteration: 25, term: torso_qw*hip_2*ankle_4, gap: 60.82079039, expert_mean: -5.832280867, learner_mean: -144.7157104, expert_std: 2.283486101}
  - {iteration: 25, term: torso_qw*hip_2*ankle_3, gap: -41.56083834, expert_mean: 10.39400874, learner_mean: 143.5416669, expert_std: 3.20368076}
