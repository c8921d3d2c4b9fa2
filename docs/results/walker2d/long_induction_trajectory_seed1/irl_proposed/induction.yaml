# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 16
terms: 24
induced:
  - {iteration: 10, term: foot_left_joint^2, gap: 32.3003656, expert_mean: 110.5149829, learner_mean: 10.42461401, expert_std: 3.098737957}
  - {iteration: 10, term: foot_joint^2, gap: 15.25980563, expert_mean: 96.25016159, learner_mean: 10.56973599, expert_std: 5.614778305}
  - {iteration: 15, term: rootz^2*rooty, gap: 9.385563962, expert_mean: 2.941493519, learner_mean: -0.3980847872, expert_std: 0.3558207392}
  - {iteration: 15, term: rootz_vel^2, gap: 9.018678891, expert_mean: 6.229838577, learner_mean: 1.337253561, expert_std: 0.5424946464}
  - {iteration: 20, term: rootz*leg_joint_vel*foot_left_joint_vel, gap: -8.980308983, expert_mean: -3.417416655, learner_mean: 12.42669206, expert_std: 1.764316656}
  - {iteration: 20, term: rooty*rootx_vel^2, gap: 7.197572741, expert_mean: 0.5245823057, learner_mean: 0.01071951854, expert_std: 0.0713938998}
  - {iteration: 25, term: foot_left_joint*foot_left_joint_vel, gap: -7.451151302, expert_mean: -25.77185557, learner_mean: -8.084735503, expert_std: 2.373743245}
  - {iteration: 25, term: thigh_left_joint*rooty_vel*thigh_joint_vel, gap: -6.982498572, expert_mean: -9.408196704, learner_mean: -3.303900077, expert_std: 0.874228124}
