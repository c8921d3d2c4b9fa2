description: "long (1e6 env steps), IRL seed 0, Walker2d second bag, feature induction every 5 iterations from iteration 10 (gap: trajectory), Ant's SAC schedule (sac.updates_per_transition 1, irl.expert_reset_prob 0); extends the 400k run of the same settings (walker2d/second_bag_induction_trajectory_ant_schedule)"
base: long
irl: {seed: 0, expert_reset_prob: 0}
induction: {every: 5, start: 10, gap: trajectory}
sac: {updates_per_transition: 1, threads: 1}
