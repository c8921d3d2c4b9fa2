# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootz*thigh_joint, gap: -1.254304973, expert_mean: -0.1148046154, learner_mean: -0.05742110068, expert_std: 0.03697706278}
  - {iteration: 10, term: thigh_joint*rootx_vel, gap: -1.14400357, expert_mean: -0.06534276576, learner_mean: -0.02545980837, expert_std: 0.03276832021}
  - {iteration: 15, term: rootz^2*rootx_vel, gap: 1.31547366, expert_mean: 0.09498207128, learner_mean: 0.06113925072, expert_std: 0.03120253069}
  - {iteration: 20, term: rootz*rootx_vel^2, gap: 1.379157007, expert_mean: 0.05326189928, learner_mean: 0.02516674597, expert_std: 0.02139157914}
  - {iteration: 20, term: rootx_vel*leg_joint_vel^2, gap: 1.337724656, expert_mean: 0.003911648442, learner_mean: 0.0009735430465, expert_std: 0.007853835558}
  - {iteration: 25, term: rooty^2, gap: 1.408281891, expert_mean: 0.02066516475, learner_mean: 0.006950010517, expert_std: 0.03266885632}
  - {iteration: 25, term: rooty^2*thigh_joint, gap: -1.474395009, expert_mean: -0.004615922171, learner_mean: -0.001379110834, expert_std: 0.009623967965}
  - {iteration: 30, term: rootz*thigh_joint*rootx_vel, gap: -6.897249767, expert_mean: -0.03613214754, learner_mean: -0.004296617156, expert_std: 0.01598083558}
