# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootz*rootx_vel^2, gap: 3.141349508, expert_mean: 0.05452225721, learner_mean: 0.01523700181, expert_std: 0.02175574774}
  - {iteration: 10, term: thigh_joint*foot_joint*rootz_vel, gap: 1.522353785, expert_mean: 0.01141231512, learner_mean: -0.005313512035, expert_std: 0.01417736028}
  - {iteration: 15, term: thigh_joint*rootx_vel, gap: -7.853453098, expert_mean: -0.06480748842, learner_mean: -0.006695979763, expert_std: 0.03228834941}
  - {iteration: 15, term: rootz*thigh_joint*rootx_vel, gap: -9.024396026, expert_mean: -0.03582246958, learner_mean: -0.003404196698, expert_std: 0.01551077093}
  - {iteration: 20, term: rootz^2*rootx_vel, gap: 1.584164949, expert_mean: 0.0961571362, learner_mean: 0.05784240137, expert_std: 0.03152417709}
  - {iteration: 25, term: rootx_vel*rootz_vel^2, gap: 1.086498128, expert_mean: 0.01088624457, learner_mean: 0.004042988988, expert_std: 0.01124712946}
  - {iteration: 25, term: foot_joint^2*rootx_vel, gap: 1.057747433, expert_mean: 0.0519731528, learner_mean: 0.02310306545, expert_std: 0.04200483751}
  - {iteration: 30, term: rootz^2*thigh_joint, gap: -1.036011339, expert_mean: -0.06352459218, learner_mean: -0.03761805675, expert_std: 0.02227789117}
