# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qw*hip_2*ankle_4, gap: 70.46614369, expert_mean: -5.832280867, learner_mean: -166.7407406, expert_std: 2.283486101}
  - {iteration: 10, term: torso_qw*hip_4*ankle_4, gap: -58.4799583, expert_mean: 10.2666933, learner_mean: 168.0880089, expert_std: 2.698724831}
  - {iteration: 15, term: hip_4*ankle_4^2, gap: -15.18305453, expert_mean: 1.053876551, learner_mean: 45.288239, expert_std: 2.913403385}
  - {iteration: 15, term: hip_2*ankle_4^2, gap: 15.05518768, expert_mean: 1.437104129, learner_mean: -50.11515257, expert_std: 3.424218802}
  - {iteration: 20, term: torso_qw*hip_2*ankle_3, gap: 50.24693039, expert_mean: 10.39400874, learner_mean: -150.5811154, expert_std: 3.20368076}
  - {iteration: 20, term: torso_qw*hip_2*ankle_2, gap: 49.45052952, expert_mean: 11.44076781, learner_mean: -157.8980684, expert_std: 3.424408956}
  - {iteration: 25, term: torso_qz^2*hip_4, gap: 51.72061547, expert_mean: 5.219149817, learner_mean: -90.39539207, expert_std: 1.848673706}
  - {iteration: 25, term: torso_qz*hip_2*ankle_4, gap: -49.47089448, expert_mean: 1.941889898, learner_mean: 101.3276738, expert_std: 2.008974871}
