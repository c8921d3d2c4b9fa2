# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootz^2*thigh_joint, gap: -1.994390187, expert_mean: -0.06474437033, learner_mean: -0.03428952678, expert_std: 0.02309534558}
  - {iteration: 10, term: rootz*rootx_vel^2, gap: 1.907637882, expert_mean: 0.05326189928, learner_mean: 0.01962831566, expert_std: 0.02139157914}
  - {iteration: 15, term: rootz^2*rootx_vel, gap: 1.342078467, expert_mean: 0.09498207128, learner_mean: 0.05825276129, expert_std: 0.03120253069}
  - {iteration: 20, term: thigh_joint*rootx_vel, gap: -7.505297573, expert_mean: -0.06534276576, learner_mean: -0.005251103574, expert_std: 0.03276832021}
  - {iteration: 20, term: thigh_joint^2, gap: 6.86702333, expert_mean: 0.04794105242, learner_mean: 0.00570180469, expert_std: 0.0381280547}
  - {iteration: 25, term: rooty^2, gap: 1.11531025, expert_mean: 0.02066516475, learner_mean: 0.008212337309, expert_std: 0.03266885632}
  - {iteration: 25, term: rooty^2*thigh_joint, gap: -1.197775173, expert_mean: -0.004615922171, learner_mean: -0.001688067142, expert_std: 0.009623967965}
  - {iteration: 30, term: thigh_joint^3, gap: -4.470332662, expert_mean: -0.01243761394, learner_mean: -0.001093576372, expert_std: 0.02050346357}
