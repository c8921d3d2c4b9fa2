# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootx_vel, gap: 31.82297244, expert_mean: 0.4487715698, learner_mean: -0.003739181639, expert_std: 0.0803152884}
  - {iteration: 10, term: front_left_knee, gap: 25.84659416, expert_mean: 0.0520714303, learner_mean: -0.5624087544, expert_std: 0.08036458616}
  - {iteration: 15, term: back_right_hip*rootx_vel, gap: -10.34012994, expert_mean: -0.1782915935, learner_mean: -0.00286422049, expert_std: 0.08891152505}
  - {iteration: 15, term: back_left_knee*rootx_vel, gap: 7.128556143, expert_mean: 0.1620110763, learner_mean: 0.007900787862, expert_std: 0.1053301156}
  - {iteration: 20, term: rootz*rootx_vel^2, gap: -7.814965169, expert_mean: -0.02351819593, learner_mean: -0.001047178765, expert_std: 0.01884910524}
  - {iteration: 20, term: back_left_knee*back_right_hip*rootx_vel, gap: -6.869880175, expert_mean: -0.06989343643, learner_mean: -0.001165644803, expert_std: 0.0559338811}
  - {iteration: 25, term: front_left_knee*rootx_vel, gap: 3.18398427, expert_mean: 0.02307067809, learner_mean: 0.002148017337, expert_std: 0.03647942404}
  - {iteration: 25, term: back_right_hip^2*rootx_vel, gap: 4.631270267, expert_mean: 0.08818510279, learner_mean: 0.004895956601, expert_std: 0.04891913329}
