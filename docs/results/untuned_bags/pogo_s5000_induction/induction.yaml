# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootz, gap: 8.966761964, expert_mean: 0.2110451974, learner_mean: -0.9788325678, expert_std: 0.2499761775}
  - {iteration: 10, term: rootz^2, gap: -5.850978541, expert_mean: 0.1070281647, learner_mean: 0.9757221441, expert_std: 0.1343331786}
  - {iteration: 15, term: rooty^2*knee, gap: 2.60912427, expert_mean: -0.03607633811, learner_mean: -0.3796875616, expert_std: 0.02384281016}
  - {iteration: 15, term: rooty*hip^2, gap: -1.639670136, expert_mean: -0.08175096198, learner_mean: 0.5377538207, expert_std: 0.05268542292}
  - {iteration: 20, term: rootz*ankle^2, gap: 2.390172899, expert_mean: 0.03973921437, learner_mean: -0.2685220238, expert_std: 0.05725238473}
  - {iteration: 20, term: hip*rootx_vel, gap: 1.869811979, expert_mean: 0.2031306401, learner_mean: -0.0003826475627, expert_std: 0.1029795563}
  - {iteration: 25, term: knee*rootx_vel^2, gap: -1.773364133, expert_mean: -0.08171022945, learner_mean: -0.01764220761, expert_std: 0.02467197037}
  - {iteration: 25, term: knee*rootx_vel, gap: -1.745033774, expert_mean: -0.1721720029, learner_mean: -0.04226458009, expert_std: 0.02924918821}
