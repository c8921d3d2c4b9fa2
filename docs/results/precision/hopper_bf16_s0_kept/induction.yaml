# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: thigh_joint*rootx_vel, gap: -3.248290507, expert_mean: -0.06534276576, learner_mean: -0.01407614811, expert_std: 0.03276832021}
  - {iteration: 10, term: thigh_joint^2, gap: 2.408817208, expert_mean: 0.04794105242, learner_mean: 0.01107054806, expert_std: 0.0381280547}
  - {iteration: 15, term: rootz^2*rootx_vel, gap: 1.014617666, expert_mean: 0.09498207128, learner_mean: 0.06447528389, expert_std: 0.03120253069}
  - {iteration: 20, term: rooty^2, gap: 1.314257603, expert_mean: 0.02066516475, learner_mean: 0.005845297943, expert_std: 0.03266885632}
  - {iteration: 25, term: thigh_joint^2*leg_joint, gap: -2.111442482, expert_mean: -0.001565429147, learner_mean: -0.0002449834713, expert_std: 0.005103260371}
  - {iteration: 25, term: rooty^2*thigh_joint, gap: -1.703206152, expert_mean: -0.004615922171, learner_mean: -0.001041604555, expert_std: 0.009623967965}
  - {iteration: 30, term: rootz*thigh_joint, gap: -2.41429497, expert_mean: -0.1148046154, learner_mean: -0.0332983229, expert_std: 0.03697706278}
  - {iteration: 30, term: thigh_joint^3, gap: -2.495773685, expert_mean: -0.01243761394, learner_mean: -0.00149879402, expert_std: 0.02050346357}
