# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: front_right_knee, gap: -24.06455864, expert_mean: -0.5693596651, learner_mean: 0.07393086399, expert_std: 0.04501774941}
  - {iteration: 10, term: rootx_vel, gap: 33.65650937, expert_mean: 0.4487715698, learner_mean: 0.0008820909335, expert_std: 0.0803152884}
  - {iteration: 15, term: back_left_knee*rootx_vel, gap: 4.886916873, expert_mean: 0.1620110763, learner_mean: 0.004235502472, expert_std: 0.1053301156}
  - {iteration: 15, term: back_right_hip*rootx_vel, gap: -4.930607796, expert_mean: -0.1782915935, learner_mean: 0.004786096636, expert_std: 0.08891152505}
  - {iteration: 20, term: rootz*rootx_vel, gap: -3.330406659, expert_mean: -0.04894811225, learner_mean: -0.001411307694, expert_std: 0.03634611545}
  - {iteration: 20, term: front_right_hip^2*rootx_vel, gap: 5.493840052, expert_mean: 0.07982969948, learner_mean: 0.003357160874, expert_std: 0.05250949376}
  - {iteration: 25, term: front_left_knee*rootx_vel, gap: 1.675765775, expert_mean: 0.02307067809, learner_mean: 0.004474995785, expert_std: 0.03647942404}
  - {iteration: 25, term: back_left_hip^2*rootx_vel, gap: 3.135786619, expert_mean: 0.06748932504, learner_mean: 0.007408343747, expert_std: 0.05215471036}
