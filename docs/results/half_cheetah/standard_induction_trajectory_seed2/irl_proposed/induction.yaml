# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rooty^3, gap: -978.614629, expert_mean: -10.71739222, learner_mean: 440.5812366, expert_std: 0.461160722}
  - {iteration: 10, term: rootz*rooty^2, gap: 930.7132102, expert_mean: -12.0650176, learner_mean: -378.9377737, expert_std: 0.3941845372}
  - {iteration: 15, term: fshin*bshin_vel, gap: 60.73328748, expert_mean: 56.30361717, learner_mean: -3.689663719, expert_std: 0.9878154696}
  - {iteration: 15, term: bthigh*fshin, gap: -59.8347857, expert_mean: -95.396196, learner_mean: -18.72976634, expert_std: 1.281301985}
  - {iteration: 20, term: fshin*bthigh_vel, gap: -55.42424199, expert_mean: -60.55191953, learner_mean: 3.703779881, expert_std: 1.159342863}
  - {iteration: 20, term: bshin*fthigh*fshin_vel, gap: -45.88433115, expert_mean: -4.023019036, learner_mean: 13.30578405, expert_std: 0.3776627588}
  - {iteration: 25, term: rootz*fshin*bthigh_vel, gap: 36.48704026, expert_mean: 15.54171933, learner_mean: 2.098335815, expert_std: 0.3684426969}
  - {iteration: 25, term: ffoot*rootz_vel^2, gap: -36.33557334, expert_mean: 2.224987856, learner_mean: 10.15910776, expert_std: 0.2183568105}
