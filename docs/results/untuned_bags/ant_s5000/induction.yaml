# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qw*ankle_1*hip_2, gap: -47.43874783, expert_mean: -8.877412896, learner_mean: 126.4304032, expert_std: 2.85226365}
  - {iteration: 10, term: torso_qw*ankle_1*hip_4, gap: -42.98731724, expert_mean: 10.72570356, learner_mean: 126.7495161, expert_std: 2.69902427}
  - {iteration: 15, term: torso_qw*ankle_3*hip_4, gap: -56.40671943, expert_mean: -14.460671, learner_mean: 174.6376157, expert_std: 3.3524071}
  - {iteration: 15, term: torso_qw*ankle_2*hip_4, gap: -56.36520183, expert_mean: -15.22203636, learner_mean: 181.0254321, expert_std: 3.481713222}
  - {iteration: 20, term: torso_qw*hip_2*ankle_2, gap: 50.49465083, expert_mean: 11.03388183, learner_mean: -178.4502359, expert_std: 3.752558234}
  - {iteration: 20, term: torso_qw*hip_2*ankle_3, gap: 49.77621461, expert_mean: 10.27341987, learner_mean: -174.6842769, expert_std: 3.715784701}
  - {iteration: 25, term: torso_qw*hip_2*hip_3, gap: 36.02984094, expert_mean: 7.006447073, learner_mean: -180.1239987, expert_std: 5.193762751}
  - {iteration: 25, term: torso_qw*hip_2*ankle_4, gap: 35.1197949, expert_mean: -5.717276114, learner_mean: -91.76546212, expert_std: 2.4501335}
