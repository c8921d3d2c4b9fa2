# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootz^2*thigh_joint, gap: -1.359397966, expert_mean: -0.06474437033, learner_mean: -0.02860819271, expert_std: 0.02309534558}
  - {iteration: 10, term: rootz*thigh_joint*rootx_vel, gap: -1.185416327, expert_mean: -0.03613214754, learner_mean: -0.01326718408, expert_std: 0.01598083558}
  - {iteration: 15, term: rootz^2*rootx_vel, gap: 1.052392633, expert_mean: 0.09498207128, learner_mean: 0.06558762939, expert_std: 0.03120253069}
  - {iteration: 20, term: thigh_joint*rootx_vel, gap: -2.37485039, expert_mean: -0.06534276576, learner_mean: -0.02084952292, expert_std: 0.03276832021}
  - {iteration: 20, term: thigh_joint^2*rootx_vel, gap: 1.893869684, expert_mean: 0.01567899027, learner_mean: 0.003693381605, expert_std: 0.01672530266}
  - {iteration: 25, term: thigh_joint, gap: -2.220287593, expert_mean: -0.2067694728, learner_mean: -0.08039569429, expert_std: 0.07202386788}
  - {iteration: 25, term: thigh_joint*foot_joint^2, gap: -1.326910518, expert_mean: -0.03422177987, learner_mean: -0.01290702914, expert_std: 0.02931999277}
  - {iteration: 30, term: rootz*rootx_vel^2, gap: 2.983918846, expert_mean: 0.05326189928, learner_mean: 0.01780164186, expert_std: 0.02139157914}
