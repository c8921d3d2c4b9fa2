# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: trajectory
selected_terms: 20
terms: 28
induced:
  - {iteration: 10, term: torso_qz*hip_2*ankle_4, gap: 50.43898218, expert_mean: 1.941889898, learner_mean: -99.38875783, expert_std: 2.008974871}
  - {iteration: 10, term: torso_qw*hip_2*ankle_4, gap: -46.21380742, expert_mean: -5.832280867, learner_mean: 99.69630605, expert_std: 2.283486101}
  - {iteration: 15, term: torso_qy*ankle_1_vel*ankle_2_vel, gap: -48.73307667, expert_mean: -0.0008829317701, learner_mean: 0.6936353155, expert_std: 0.01425147548}
  - {iteration: 15, term: torso_qy*ankle_2_vel^2, gap: -39.51383973, expert_mean: 0.01010415555, learner_mean: 3.469765945, expert_std: 0.08755569725}
  - {iteration: 20, term: torso_qz*hip_4*ankle_4, gap: 31.78865732, expert_mean: -2.88050273, learner_mean: -66.95233918, expert_std: 2.015556549}
  - {iteration: 20, term: torso_qz*ankle_1*hip_2, gap: 31.35164384, expert_mean: 2.972377717, learner_mean: -68.80914918, expert_std: 2.289561825}
  - {iteration: 25, term: ankle_4*hip_1_vel*ankle_2_vel, gap: 34.81937675, expert_mean: -0.02872669654, learner_mean: -0.9105139488, expert_std: 0.02532461332}
  - {iteration: 25, term: ankle_4*ankle_2_vel^2, gap: -32.93344258, expert_mean: 0.2179148199, learner_mean: 4.332997017, expert_std: 0.1249514741}
