# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 16
terms: 24
induced:
  - {iteration: 10, term: foot_left_joint^2, gap: 30.17610123, expert_mean: 110.5149829, learner_mean: 17.00715266, expert_std: 3.098737957}
  - {iteration: 10, term: foot_joint^2, gap: 13.94544197, expert_mean: 96.25016159, learner_mean: 17.94959655, expert_std: 5.614778305}
  - {iteration: 15, term: rootz*foot_joint*foot_left_joint_vel, gap: 13.45647213, expert_mean: -0.0894125416, learner_mean: -17.18074939, expert_std: 1.270120183}
  - {iteration: 15, term: rootz^2*rooty, gap: 11.41308351, expert_mean: 2.941493519, learner_mean: -1.11951829, expert_std: 0.3558207392}
  - {iteration: 20, term: thigh_left_joint*rooty_vel*thigh_joint_vel, gap: -9.920268233, expert_mean: -9.408196704, learner_mean: -0.7356192171, expert_std: 0.874228124}
  - {iteration: 20, term: leg_joint_vel*foot_joint_vel*leg_left_joint_vel, gap: 9.050784579, expert_mean: 0.3581059749, learner_mean: -9.746647659, expert_std: 1.116450573}
  - {iteration: 25, term: rootz*thigh_joint_vel*foot_joint_vel, gap: 9.975293274, expert_mean: 6.341838405, learner_mean: -18.41502223, expert_std: 2.481817823}
  - {iteration: 25, term: thigh_joint_vel*foot_joint_vel, gap: 9.37588665, expert_mean: 14.15786645, learner_mean: -36.57216111, expert_std: 5.410691219}
