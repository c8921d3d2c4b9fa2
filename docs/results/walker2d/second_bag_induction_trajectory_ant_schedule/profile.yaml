description: "standard (400k env steps), IRL seed 0, Walker2d second bag, feature induction every 5 iterations from iteration 10 (gap: trajectory), Ant's SAC schedule (sac.updates_per_transition 1, irl.expert_reset_prob 0)"
base: standard
irl: {seed: 0, expert_reset_prob: 0}
induction: {every: 5, start: 10, gap: trajectory}
sac: {updates_per_transition: 1, threads: 1}
