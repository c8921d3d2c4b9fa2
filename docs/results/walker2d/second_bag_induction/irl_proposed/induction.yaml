# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: expert_std
selected_terms: 16
terms: 17
induced:
  - {iteration: 45, term: rootz*leg_joint^2, gap: -3.408652874, expert_mean: 0.002536320549, learner_mean: 0.02863912158, expert_std: 0.007657805589}
