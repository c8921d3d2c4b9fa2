# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 16
terms: 24
induced:
  - {iteration: 10, term: foot_left_joint^2, gap: 26.2976902, expert_mean: 119.2729596, learner_mean: 9.604333941, expert_std: 4.170275975}
  - {iteration: 10, term: foot_joint^2, gap: 14.42305382, expert_mean: 97.12015748, learner_mean: 14.60298482, expert_std: 5.721199804}
  - {iteration: 15, term: thigh_joint_vel^2, gap: 12.27165985, expert_mean: 81.17752648, learner_mean: 10.72205751, expert_std: 5.741315342}
  - {iteration: 15, term: rootz*thigh_left_joint, gap: -9.595210203, expert_mean: -34.93121117, learner_mean: -5.782664969, expert_std: 3.037822578}
  - {iteration: 20, term: leg_joint*rooty_vel*foot_joint_vel, gap: 8.26677957, expert_mean: 1.224581493, learner_mean: -1.99456474, expert_std: 0.3894075324}
  - {iteration: 20, term: foot_left_joint_vel^2, gap: 8.190986197, expert_mean: 154.898146, learner_mean: 22.75640894, expert_std: 16.13257963}
  - {iteration: 25, term: thigh_left_joint_vel^2, gap: 8.401969436, expert_mean: 116.8910213, learner_mean: 19.2092412, expert_std: 11.62605754}
  - {iteration: 25, term: thigh_left_joint*rooty_vel*thigh_joint_vel, gap: -7.719736192, expert_mean: -9.130311222, learner_mean: -0.4225300461, expert_std: 1.127989475}
