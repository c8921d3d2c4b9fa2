# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: thigh_joint^2, gap: 7.096326113, expert_mean: 40.95124698, learner_mean: 2.076856899, expert_std: 5.478100846}
  - {iteration: 10, term: thigh_joint^2*rootx_vel, gap: 6.678220745, expert_mean: 13.39299349, learner_mean: 0.1951843556, expert_std: 1.976246315}
  - {iteration: 15, term: leg_joint^3, gap: 35.92971273, expert_mean: -0.4605144265, learner_mean: -7.006270428, expert_std: 0.1821822526}
  - {iteration: 15, term: leg_joint^2*foot_joint, gap: 24.12887036, expert_mean: -0.8584056808, learner_mean: -6.093731911, expert_std: 0.2169735322}
  - {iteration: 20, term: leg_joint*foot_joint, gap: 6.358571507, expert_mean: 5.59742998, learner_mean: -2.827610156, expert_std: 1.324989446}
  - {iteration: 20, term: thigh_joint*rootx_vel^2, gap: -5.987652688, expert_mean: -18.32020784, learner_mean: -1.629829656, expert_std: 2.787465982}
  - {iteration: 25, term: leg_joint*foot_joint*rootx_vel, gap: 7.573654975, expert_mean: 1.88966274, learner_mean: -1.03148904, expert_std: 0.3856990832}
  - {iteration: 25, term: rootz*thigh_joint^2, gap: 6.652409228, expert_mean: 22.33392414, learner_mean: 1.10487256, expert_std: 3.19118245}
