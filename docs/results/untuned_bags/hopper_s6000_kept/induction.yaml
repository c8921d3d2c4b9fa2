# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: thigh_joint^2, gap: 2.78400172, expert_mean: 0.04598156425, learner_mean: 0.01149423673, expert_std: 0.03619871807}
  - {iteration: 10, term: thigh_joint^3, gap: -4.086272438, expert_mean: -0.01163746061, learner_mean: -0.001746151953, expert_std: 0.01924956052}
  - {iteration: 15, term: rootx_vel*foot_joint_vel^2, gap: 3.587526561, expert_mean: 0.04902928273, learner_mean: 0.007741703125, expert_std: 0.04508556044}
  - {iteration: 15, term: thigh_joint*rootx_vel, gap: -1.776074833, expert_mean: -0.06480748842, learner_mean: -0.02244090655, expert_std: 0.03228834941}
  - {iteration: 20, term: thigh_joint*leg_joint, gap: 2.667257963, expert_mean: 0.006674214329, learner_mean: 0.0006490908043, expert_std: 0.01238232126}
  - {iteration: 20, term: leg_joint*rootx_vel, gap: -2.350151513, expert_mean: -0.01111720293, learner_mean: -0.001255990369, expert_std: 0.01797687135}
  - {iteration: 25, term: rootz*thigh_joint, gap: -1.064301331, expert_mean: -0.1126325565, learner_mean: -0.06586929903, expert_std: 0.03548866866}
  - {iteration: 30, term: rootz*rootx_vel^2, gap: 1.825600551, expert_mean: 0.05452225721, learner_mean: 0.02018945851, expert_std: 0.02175574774}
