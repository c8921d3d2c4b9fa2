# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 14
induced:
  - {iteration: 10, term: rootx_vel, gap: 33.65650937, expert_mean: 0.4487715698, learner_mean: 0.0008820909335, expert_std: 0.0803152884}
  - {iteration: 10, term: front_right_knee, gap: -24.06455864, expert_mean: -0.5693596651, learner_mean: 0.07393086399, expert_std: 0.04501774941}
