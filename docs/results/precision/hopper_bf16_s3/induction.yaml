# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootz^2*rootx_vel, gap: 1.416609004, expert_mean: 0.09498207128, learner_mean: 0.04801298057, expert_std: 0.03120253069}
  - {iteration: 15, term: thigh_joint*rootx_vel, gap: -19.83311456, expert_mean: -0.06534276576, learner_mean: -0.000352980898, expert_std: 0.03276832021}
  - {iteration: 15, term: foot_joint^2*rootx_vel, gap: 12.27495274, expert_mean: 0.05113688568, learner_mean: 0.0004855023164, expert_std: 0.04126401497}
  - {iteration: 20, term: rootz*thigh_joint*rootx_vel, gap: -1.173339587, expert_mean: -0.03613214754, learner_mean: -0.01440203078, expert_std: 0.01598083558}
  - {iteration: 25, term: rootz*rootx_vel^2, gap: 1.484664777, expert_mean: 0.05326189928, learner_mean: 0.02043321781, expert_std: 0.02139157914}
  - {iteration: 25, term: rootz^2*thigh_joint, gap: -1.308880445, expert_mean: -0.06474437033, learner_mean: -0.03085500685, expert_std: 0.02309534558}
  - {iteration: 40, term: rootz*rootz_vel^2, gap: 1.361011969, expert_mean: 0.01769708777, learner_mean: 0.005906064075, expert_std: 0.01692441341}
  - {iteration: 50, term: rooty*foot_joint*rootz_vel, gap: 1.157498085, expert_mean: 0.004321071543, learner_mean: -0.0006141582195, expert_std: 0.01068686007}
