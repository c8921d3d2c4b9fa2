# Feature induction: the terms added during IRL to the selection's (selection.yaml), with the gap that chose each;
# reward.yaml holds the current set
gap: gain
selected_terms: 12
terms: 20
induced:
  - {iteration: 10, term: rootx_vel^2, gap: 3.801358328, expert_mean: 0.1555624217, learner_mean: 0.02790104535, expert_std: 0.08685909269}
  - {iteration: 10, term: fthigh*rootx_vel^2, gap: 4.861459486, expert_mean: 0.05699006719, learner_mean: 0.002212154465, expert_std: 0.04688543407}
  - {iteration: 15, term: bthigh*fshin*rootx_vel, gap: -2.838570309, expert_mean: -0.0308118149, learner_mean: 0.0001828573511, expert_std: 0.02432043674}
  - {iteration: 15, term: rootx_vel*bthigh_vel*fshin_vel, gap: -2.326295501, expert_mean: -0.04871199854, learner_mean: 0.004019797985, expert_std: 0.03014635599}
  - {iteration: 20, term: bshin*fshin*rootx_vel, gap: 2.100217923, expert_mean: 0.02531836582, learner_mean: -0.002554804942, expert_std: 0.0180678582}
  - {iteration: 20, term: rootx_vel*bshin_vel*fshin_vel, gap: 1.856029201, expert_mean: 0.02445528082, learner_mean: -0.002359351202, expert_std: 0.01743009384}
  - {iteration: 25, term: rootx_vel*bthigh_vel^2, gap: 1.604407867, expert_mean: 0.0575011888, learner_mean: 0.01713907445, expert_std: 0.03925255673}
  - {iteration: 25, term: bthigh*bthigh_vel*bfoot_vel, gap: -1.506854839, expert_mean: -0.005385414159, learner_mean: 0.02804548376, expert_std: 0.04927619622}
