# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: leg_joint^3, gap: 27.49326301, expert_mean: -0.4605144265, learner_mean: -5.469299014, expert_std: 0.1821822526}
  - {iteration: 10, term: leg_joint^2, gap: -16.69215206, expert_mean: 3.361544902, learner_mean: 14.95692897, expert_std: 0.6946608222}
  - {iteration: 15, term: rootz*leg_joint^2, gap: -23.77157414, expert_mean: 1.824569475, learner_mean: 10.71297698, expert_std: 0.3739090835}
  - {iteration: 15, term: thigh_joint_vel^2*leg_joint_vel, gap: -13.79396428, expert_mean: -0.150746116, learner_mean: 1.4554455, expert_std: 0.116441625}
  - {iteration: 20, term: foot_joint*thigh_joint_vel*leg_joint_vel, gap: 16.3350924, expert_mean: 0.05476553631, learner_mean: -2.085214384, expert_std: 0.1310050698}
  - {iteration: 20, term: foot_joint_vel^3, gap: -10.35693904, expert_mean: -14.69970371, learner_mean: 13.79811082, expert_std: 2.751567276}
  - {iteration: 25, term: rooty*leg_joint, gap: 28.45694468, expert_mean: 1.166419009, learner_mean: -13.87379048, expert_std: 0.5285250986}
  - {iteration: 25, term: rooty*leg_joint^2, gap: -27.88543436, expert_mean: -0.1806283817, learner_mean: 2.421530161, expert_std: 0.09331604838}
