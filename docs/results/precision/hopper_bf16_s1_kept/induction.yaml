# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootz_vel*leg_joint_vel*foot_joint_vel, gap: 3.632681221, expert_mean: 0.005289053087, learner_mean: -0.0002108280931, expert_std: 0.01514000499}
  - {iteration: 10, term: rootz*rootx_vel^2, gap: 2.961479296, expert_mean: 0.05326189928, learner_mean: 0.01312785139, expert_std: 0.02139157914}
  - {iteration: 15, term: thigh_joint*rootx_vel, gap: -3.315261709, expert_mean: -0.06534276576, learner_mean: -0.01280638394, expert_std: 0.03276832021}
  - {iteration: 15, term: rooty^2, gap: 1.62758985, expert_mean: 0.02066516475, learner_mean: 0.005604849298, expert_std: 0.03266885632}
  - {iteration: 20, term: rooty^2*thigh_joint, gap: -2.193991706, expert_mean: -0.004615922171, learner_mean: -0.001128324522, expert_std: 0.009623967965}
  - {iteration: 20, term: rootx_vel*foot_joint_vel^2, gap: 2.171614132, expert_mean: 0.04845129771, learner_mean: 0.01027617527, expert_std: 0.04448889295}
  - {iteration: 25, term: foot_joint^2*rootx_vel, gap: 9.754190838, expert_mean: 0.05113688568, learner_mean: 0.001549193453, expert_std: 0.04126401497}
  - {iteration: 25, term: rootz_vel^2, gap: 2.209396142, expert_mean: 0.03339446018, learner_mean: 0.004930435518, expert_std: 0.03348595263}
