# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootz^2*rootx_vel, gap: 2.002085847, expert_mean: 0.1030769813, learner_mean: 0.05524209903, expert_std: 0.03434579622}
  - {iteration: 10, term: rooty, gap: -1.707017166, expert_mean: -0.03082708541, learner_mean: 0.1551708749, expert_std: 0.1374114609}
  - {iteration: 15, term: rooty*thigh_joint, gap: 1.225911719, expert_mean: 0.007514006505, learner_mean: -0.02324658149, expert_std: 0.03109313907}
  - {iteration: 15, term: rooty*foot_joint^2, gap: -1.334923052, expert_mean: -0.009552832979, learner_mean: 0.02784939453, expert_std: 0.02851406742}
  - {iteration: 20, term: rooty*rootz_vel^2, gap: -1.154191278, expert_mean: -0.002247012406, learner_mean: 0.004119117539, expert_std: 0.006173582853}
  - {iteration: 20, term: rootz^2*thigh_joint, gap: -1.051873227, expert_mean: -0.06174415402, learner_mean: -0.03615786184, expert_std: 0.02219011022}
  - {iteration: 25, term: rooty*foot_joint*rootz_vel, gap: 1.144337207, expert_mean: 0.004271529986, learner_mean: -0.006126131872, expert_std: 0.01052557616}
  - {iteration: 50, term: foot_joint*leg_joint_vel*foot_joint_vel, gap: -1.002406138, expert_mean: -0.008022885893, learner_mean: -0.0005249339303, expert_std: 0.01924241035}
