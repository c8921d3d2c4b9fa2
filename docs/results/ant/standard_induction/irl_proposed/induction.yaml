# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: expert_std
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: ankle_1*ankle_3*ankle_4, gap: 18.70589108, expert_mean: -0.02300661838, learner_mean: -0.2165329296, expert_std: 0.01034574137}
  - {iteration: 10, term: ankle_1*ankle_2*ankle_4, gap: 18.31351082, expert_mean: -0.02394520387, learner_mean: -0.2101867352, expert_std: 0.01016962466}
  - {iteration: 15, term: torso_qz*ankle_3^2, gap: -11.65616509, expert_mean: -0.01799151703, learner_mean: 0.07651660115, expert_std: 0.008107994132}
  - {iteration: 15, term: torso_qz*ankle_3*ankle_4, gap: 8.99880611, expert_mean: 0.01996341135, learner_mean: -0.05799582045, expert_std: 0.008663286091}
  - {iteration: 20, term: torso_qw*ankle_3^2, gap: -11.69477231, expert_mean: 0.04098202771, learner_mean: 0.1823964706, expert_std: 0.01209210741}
  - {iteration: 20, term: torso_qw*hip_1*ankle_3, gap: -11.36009691, expert_mean: -0.08157660414, learner_mean: 0.1756444024, expert_std: 0.02264250108}
  - {iteration: 25, term: torso_qz*ankle_2*ankle_3, gap: 29.8263794, expert_mean: -0.01872179125, learner_mean: -0.247763986, expert_std: 0.007679181964}
  - {iteration: 25, term: torso_qz*ankle_2^2, gap: 27.68336298, expert_mean: -0.01957111584, learner_mean: -0.2537745591, expert_std: 0.008460079196}
