# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: fshin_vel^2, gap: 5.452078332, expert_mean: 0.1234828839, learner_mean: 0.01378068041, expert_std: 0.06017171696}
  - {iteration: 10, term: rootx_vel*fshin_vel^2, gap: 7.873779794, expert_mean: 0.04689211426, learner_mean: -0.003692301925, expert_std: 0.02962144922}
  - {iteration: 15, term: bthigh_vel*fshin_vel, gap: -4.660300298, expert_mean: -0.1274930744, learner_mean: -0.0071269995, expert_std: 0.05599652852}
  - {iteration: 15, term: bthigh_vel^2, gap: 3.966466936, expert_mean: 0.152221824, learner_mean: 0.02409243905, expert_std: 0.07527137056}
  - {iteration: 20, term: rootx_vel*bthigh_vel^2, gap: 13.98162588, expert_mean: 0.06215652692, learner_mean: -0.002953101664, expert_std: 0.04453931973}
  - {iteration: 20, term: rootx_vel*bthigh_vel*bshin_vel, gap: -11.14466823, expert_mean: -0.03295788355, learner_mean: 0.0003697982311, expert_std: 0.0299045975}
  - {iteration: 25, term: fthigh*rootx_vel, gap: 3.130063812, expert_mean: 0.1282012649, learner_mean: 0.006782823905, expert_std: 0.08912125948}
  - {iteration: 25, term: rootx_vel^2, gap: 5.591760341, expert_mean: 0.1614933599, learner_mean: 0.01999250192, expert_std: 0.09069318584}
