# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qx*hip_1_vel*ankle_2_vel, gap: -31.1953659, expert_mean: 0.001727229509, learner_mean: 0.3064237618, expert_std: 0.009767365233}
  - {iteration: 10, term: torso_qy*hip_1_vel*ankle_2_vel, gap: -27.86169746, expert_mean: -0.0004275137037, learner_mean: 0.2274773135, expert_std: 0.008179861529}
  - {iteration: 15, term: torso_qw*ankle_1*hip_2, gap: -37.23614653, expert_mean: -9.292708353, learner_mean: 93.07771952, expert_std: 2.749221856}
  - {iteration: 15, term: torso_qw*hip_2*hip_3, gap: -32.55135367, expert_mean: 6.576646029, learner_mean: 172.1199255, expert_std: 5.08560354}
  - {iteration: 20, term: torso_qw*ankle_3*hip_4, gap: 49.98190375, expert_mean: -14.26278332, learner_mean: -177.4904148, expert_std: 3.265734581}
  - {iteration: 20, term: torso_qw*hip_4*ankle_4, gap: -44.9143814, expert_mean: 10.26183971, learner_mean: 129.7359532, expert_std: 2.660041388}
  - {iteration: 25, term: torso_qw*ankle_1*hip_4, gap: 30.09608999, expert_mean: 10.72341897, learner_mean: -72.63583875, expert_std: 2.76977035}
  - {iteration: 25, term: torso_qw*ankle_2*hip_4, gap: -23.67403524, expert_mean: -15.01402987, learner_mean: 65.20925725, expert_std: 3.388661304}
