# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 16
terms: 24
induced:
  - {iteration: 10, term: foot_left_joint^2, gap: 25.69540426, expert_mean: 119.2729596, learner_mean: 12.11603251, expert_std: 4.170275975}
  - {iteration: 10, term: foot_joint^2, gap: 13.97177244, expert_mean: 97.12015748, learner_mean: 17.18485575, expert_std: 5.721199804}
  - {iteration: 15, term: rootz*thigh_left_joint, gap: -8.265786785, expert_mean: -34.93121117, learner_mean: -9.821217447, expert_std: 3.037822578}
  - {iteration: 15, term: thigh_joint_vel^2, gap: 6.681279482, expert_mean: 81.17752648, learner_mean: 42.81819409, expert_std: 5.741315342}
  - {iteration: 20, term: thigh_left_joint_vel^2, gap: 6.979780301, expert_mean: 116.8910213, learner_mean: 35.74369391, expert_std: 11.62605754}
  - {iteration: 20, term: foot_left_joint_vel^2, gap: 6.969814431, expert_mean: 154.898146, learner_mean: 42.4570597, expert_std: 16.13257963}
  - {iteration: 25, term: rootz^2*rooty, gap: 7.032401232, expert_mean: 2.348030157, learner_mean: -0.7287144693, expert_std: 0.4375098241}
  - {iteration: 25, term: foot_left_joint*thigh_left_joint_vel, gap: 7.026306833, expert_mean: 15.46807121, learner_mean: -10.63890263, expert_std: 3.71560401}
