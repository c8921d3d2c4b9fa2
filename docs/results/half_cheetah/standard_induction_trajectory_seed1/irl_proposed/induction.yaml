# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootz*rooty^2, gap: 1965.040436, expert_mean: -12.0650176, learner_mean: -786.6535723, expert_std: 0.3941845372}
  - {iteration: 10, term: rooty^3, gap: -1902.119018, expert_mean: -10.71739222, learner_mean: 866.4651873, expert_std: 0.461160722}
  - {iteration: 15, term: rootx_vel*bthigh_vel, gap: 59.61883483, expert_mean: 71.61318475, learner_mean: 14.03099921, expert_std: 0.9658388275}
  - {iteration: 15, term: rootx_vel*bshin_vel, gap: -59.5510664, expert_mean: -44.19420339, learner_mean: -6.549626774, expert_std: 0.6321394208}
  - {iteration: 20, term: fthigh*ffoot_vel^2, gap: -61.80261992, expert_mean: 10.67930234, learner_mean: 33.90587807, expert_std: 0.3758186264}
  - {iteration: 20, term: bshin*fthigh_vel*ffoot_vel, gap: -58.45278515, expert_mean: -4.910025106, learner_mean: 8.608105761, expert_std: 0.2312658128}
  - {iteration: 25, term: ffoot*fthigh_vel^2, gap: -47.00823557, expert_mean: 9.987467879, learner_mean: 35.3178251, expert_std: 0.5388493509}
  - {iteration: 25, term: rootz_vel*fthigh_vel^2, gap: 46.57217524, expert_mean: -3.216142897, learner_mean: -10.63318352, expert_std: 0.1592590552}
