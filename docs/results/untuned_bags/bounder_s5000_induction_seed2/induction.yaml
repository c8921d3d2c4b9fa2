# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootx_vel, gap: 40.63907277, expert_mean: 0.4487715698, learner_mean: 0.001365399844, expert_std: 0.0803152884}
  - {iteration: 10, term: front_right_hip^2*back_left_hip, gap: -20.98861346, expert_mean: -0.02308909638, learner_mean: 0.1231847452, expert_std: 0.06969199843}
  - {iteration: 15, term: back_right_hip*rootx_vel, gap: -12.08389398, expert_mean: -0.1782915935, learner_mean: 0.003477864222, expert_std: 0.08891152505}
  - {iteration: 15, term: back_left_knee*rootx_vel, gap: 7.867624195, expert_mean: 0.1620110763, learner_mean: 0.00163144402, expert_std: 0.1053301156}
  - {iteration: 20, term: rootz*rootx_vel, gap: -2.775794293, expert_mean: -0.04894811225, learner_mean: -0.001804383787, expert_std: 0.03634611545}
  - {iteration: 20, term: rootx_vel*back_left_hip_vel*back_left_knee_vel, gap: -5.59593887, expert_mean: -0.02392649828, learner_mean: -0.0006784449864, expert_std: 0.03299008334}
  - {iteration: 25, term: front_left_knee*rootx_vel, gap: 1.403935739, expert_mean: 0.02307067809, learner_mean: 0.001085929487, expert_std: 0.03647942404}
  - {iteration: 25, term: front_right_hip^2*rootx_vel, gap: 5.000985317, expert_mean: 0.07982969948, learner_mean: 0.004654375349, expert_std: 0.05250949376}
