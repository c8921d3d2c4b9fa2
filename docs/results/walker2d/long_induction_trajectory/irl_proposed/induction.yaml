# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 16
terms: 24
induced:
  - {iteration: 10, term: foot_left_joint^2, gap: 29.68209688, expert_mean: 110.5149829, learner_mean: 18.5379427, expert_std: 3.098737957}
  - {iteration: 10, term: foot_joint^2, gap: 13.05204366, expert_mean: 96.25016159, learner_mean: 22.96583004, expert_std: 5.614778305}
  - {iteration: 15, term: rootz^2*rooty, gap: 9.481028709, expert_mean: 2.941493519, learner_mean: -0.4320531241, expert_std: 0.3558207392}
  - {iteration: 15, term: foot_joint*foot_left_joint*foot_left_joint_vel, gap: 8.289225303, expert_mean: 6.322189252, learner_mean: -1.26248312, expert_std: 0.9150037663}
  - {iteration: 20, term: rootz_vel^2, gap: 7.936490961, expert_mean: 6.229838577, learner_mean: 1.92433472, expert_std: 0.5424946464}
  - {iteration: 20, term: rooty*rootx_vel^2, gap: 7.760512982, expert_mean: 0.5245823057, learner_mean: -0.02947098057, expert_std: 0.0713938998}
  - {iteration: 25, term: foot_left_joint*foot_left_joint_vel, gap: -8.010337658, expert_mean: -25.77185557, learner_mean: -6.757370667, expert_std: 2.373743245}
  - {iteration: 25, term: thigh_left_joint*rooty_vel*thigh_joint_vel, gap: -7.926168449, expert_mean: -9.408196704, learner_mean: -2.47891733, expert_std: 0.874228124}
