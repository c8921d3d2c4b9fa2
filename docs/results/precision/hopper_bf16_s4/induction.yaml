# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootz^2*rootx_vel, gap: 1.70626816, expert_mean: 0.09498207128, learner_mean: 0.04991599558, expert_std: 0.03120253069}
  - {iteration: 20, term: thigh_joint*rootx_vel, gap: -4.128680455, expert_mean: -0.06534276576, learner_mean: -0.01175809203, expert_std: 0.03276832021}
  - {iteration: 20, term: thigh_joint^2, gap: 3.08868316, expert_mean: 0.04794105242, learner_mean: 0.008985810832, expert_std: 0.0381280547}
  - {iteration: 25, term: rootz*thigh_joint, gap: -1.120916192, expert_mean: -0.1148046154, learner_mean: -0.05634706001, expert_std: 0.03697706278}
  - {iteration: 30, term: thigh_joint, gap: -1.132162258, expert_mean: -0.2067694728, learner_mean: -0.1078693534, expert_std: 0.07202386788}
  - {iteration: 30, term: thigh_joint^3, gap: -1.005893374, expert_mean: -0.01243761394, learner_mean: -0.004058874091, expert_std: 0.02050346357}
  - {iteration: 35, term: foot_joint^2*rootx_vel, gap: 1.175880043, expert_mean: 0.05113688568, learner_mean: 0.02399504181, expert_std: 0.04126401497}
  - {iteration: 35, term: thigh_joint*leg_joint*rootx_vel, gap: 1.12285403, expert_mean: 0.002247880146, learner_mean: 0.0006581260174, expert_std: 0.00453912968}
