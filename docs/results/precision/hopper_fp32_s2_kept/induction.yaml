# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: thigh_joint*rootx_vel, gap: -4.240559211, expert_mean: -0.06534276576, learner_mean: -0.01507971482, expert_std: 0.03276832021}
  - {iteration: 10, term: rootz*rootx_vel^2, gap: 7.49927862, expert_mean: 0.05326189928, learner_mean: 0.008156640092, expert_std: 0.02139157914}
  - {iteration: 15, term: rootz^2*thigh_joint, gap: -1.709388279, expert_mean: -0.06474437033, learner_mean: -0.02798681313, expert_std: 0.02309534558}
  - {iteration: 15, term: rooty, gap: -1.15908119, expert_mean: -0.03306823475, learner_mean: 0.09728205574, expert_std: 0.139898737}
  - {iteration: 20, term: leg_joint, gap: 1.571064801, expert_mean: -0.03440689391, learner_mean: -0.2793015862, expert_std: 0.0524545449}
  - {iteration: 20, term: rootz*thigh_joint*rootx_vel, gap: -1.226066973, expert_mean: -0.03613214754, learner_mean: -0.01385973603, expert_std: 0.01598083558}
  - {iteration: 25, term: rootz*thigh_joint, gap: -1.322326846, expert_mean: -0.1148046154, learner_mean: -0.04970446156, expert_std: 0.03697706278}
  - {iteration: 25, term: rootx_vel*rootz_vel^2, gap: 1.140712543, expert_mean: 0.0102625042, learner_mean: 0.003748011723, expert_std: 0.01055054969}
