# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 16
terms: 24
induced:
  - {iteration: 10, term: leg_joint*thigh_left_joint, gap: 2.269159803, expert_mean: 0.005220587827, learner_mean: 0.0005318436645, expert_std: 0.01103551489}
  - {iteration: 10, term: thigh_joint*thigh_left_joint, gap: 2.473216106, expert_mean: 0.005453944012, learner_mean: 0.0006475957313, expert_std: 0.0109387399}
  - {iteration: 15, term: thigh_left_joint^2*rootx_vel, gap: 7.011457797, expert_mean: 0.002376821065, learner_mean: -8.715832579e-05, expert_std: 0.003514218387}
  - {iteration: 15, term: leg_left_joint*rootx_vel, gap: -5.683097397, expert_mean: -0.01814682227, learner_mean: 0.0004951482192, expert_std: 0.02379531771}
  - {iteration: 20, term: foot_left_joint^2*rootx_vel, gap: 2.988973588, expert_mean: 0.02473025575, learner_mean: -0.003065556748, expert_std: 0.02274525647}
  - {iteration: 20, term: foot_joint^2*rootx_vel, gap: 2.53675473, expert_mean: 0.02051666449, learner_mean: -0.003100099738, expert_std: 0.0173096313}
  - {iteration: 25, term: foot_joint*rootx_vel*rootz_vel, gap: -1.577746656, expert_mean: -0.003861682409, learner_mean: -3.899909618e-05, expert_std: 0.004995548584}
  - {iteration: 25, term: rooty*rootx_vel*leg_left_joint_vel, gap: 1.478159484, expert_mean: 0.0007632256473, learner_mean: -6.469807997e-05, expert_std: 0.00104209602}
