# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootx_vel*bthigh_vel*fshin_vel, gap: -13.31453125, expert_mean: -0.04923503789, learner_mean: 0.001881359456, expert_std: 0.03331097847}
  - {iteration: 10, term: rootx_vel*fshin_vel^2, gap: 9.626455797, expert_mean: 0.04752923856, learner_mean: -0.002430174395, expert_std: 0.03048083346}
  - {iteration: 15, term: rootx_vel*bthigh_vel^2, gap: 2.972391501, expert_mean: 0.06065365908, learner_mean: -0.003643408105, expert_std: 0.04835482973}
  - {iteration: 15, term: fshin_vel^2, gap: 2.930908969, expert_mean: 0.1439169684, learner_mean: 0.03010062694, expert_std: 0.0695382445}
  - {iteration: 20, term: fthigh*rootx_vel^2, gap: 4.533739606, expert_mean: 0.05257727251, learner_mean: -0.003128772364, expert_std: 0.04732791248}
  - {iteration: 20, term: rootx_vel^3, gap: 3.449879736, expert_mean: 0.06151810562, learner_mean: 0.003927214139, expert_std: 0.05529795752}
  - {iteration: 25, term: ffoot*fshin_vel^2, gap: 3.511804524, expert_mean: 0.03935071252, learner_mean: -0.0112891364, expert_std: 0.04296378992}
  - {iteration: 25, term: fthigh*bthigh_vel*fshin_vel, gap: -2.95465555, expert_mean: -0.04068762879, learner_mean: 0.00460984863, expert_std: 0.02412145378}
