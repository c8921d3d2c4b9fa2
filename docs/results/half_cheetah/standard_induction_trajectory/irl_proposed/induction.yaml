# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootz*rooty^2, gap: 1488.602415, expert_mean: -12.0650176, learner_mean: -598.8490718, expert_std: 0.3941845372}
  - {iteration: 10, term: rooty^3, gap: -1428.699679, expert_mean: -10.71739222, learner_mean: 648.142783, expert_std: 0.461160722}
  - {iteration: 15, term: rooty^2*bfoot, gap: 107.7403397, expert_mean: -5.990622976, learner_mean: -34.26910683, expert_std: 0.2624688575}
  - {iteration: 15, term: rooty*bfoot, gap: -92.02854728, expert_mean: 22.8255602, learner_mean: 109.0398362, expert_std: 0.9368210035}
  - {iteration: 20, term: bthigh*fthigh*ffoot, gap: -34.47911778, expert_mean: -3.387178538, learner_mean: 14.03215491, expert_std: 0.5052140125}
  - {iteration: 20, term: bshin*ffoot, gap: 33.82230808, expert_mean: 20.36294069, learner_mean: -27.96054225, expert_std: 1.428745869}
  - {iteration: 25, term: ffoot^2*bfoot_vel, gap: -34.40436225, expert_mean: -7.287562481, learner_mean: 20.61337219, expert_std: 0.8109708434}
  - {iteration: 25, term: rooty*ffoot*bfoot_vel, gap: 33.97945487, expert_mean: 2.563568963, learner_mean: -10.11739729, expert_std: 0.3731951057}
