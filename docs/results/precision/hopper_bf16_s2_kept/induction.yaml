# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: thigh_joint*rootx_vel, gap: -1.482198535, expert_mean: -0.06534276576, learner_mean: -0.02037787011, expert_std: 0.03276832021}
  - {iteration: 10, term: rootz*thigh_joint, gap: -1.605090761, expert_mean: -0.1148046154, learner_mean: -0.04520768771, expert_std: 0.03697706278}
  - {iteration: 15, term: rootz*thigh_joint*rootx_vel, gap: -3.493898522, expert_mean: -0.03613214754, learner_mean: -0.01035880656, expert_std: 0.01598083558}
  - {iteration: 15, term: thigh_joint^2, gap: 1.307861352, expert_mean: 0.04794105242, learner_mean: 0.02023578886, expert_std: 0.0381280547}
  - {iteration: 20, term: rootx_vel*rootz_vel^2, gap: 3.326718882, expert_mean: 0.0102625042, learner_mean: 0.001918997559, expert_std: 0.01055054969}
  - {iteration: 20, term: foot_joint*rootx_vel*rootz_vel, gap: -3.166387829, expert_mean: -0.01752607475, learner_mean: -0.003050651951, expert_std: 0.01822645763}
  - {iteration: 25, term: foot_joint^2*rootx_vel, gap: 1.691220533, expert_mean: 0.05113688568, learner_mean: 0.0158353648, expert_std: 0.04126401497}
  - {iteration: 25, term: rootx_vel*foot_joint_vel^2, gap: 1.639485085, expert_mean: 0.04845129771, learner_mean: 0.01197500127, expert_std: 0.04448889295}
