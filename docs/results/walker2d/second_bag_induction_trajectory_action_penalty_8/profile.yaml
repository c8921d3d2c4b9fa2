description: "standard (400k env steps), IRL seed 0, Walker2d second bag, feature induction every 5 iterations from iteration 10 (gap: trajectory), sac.action_penalty 8"
base: standard
irl: {seed: 0}
induction: {every: 5, start: 10, gap: trajectory}
sac: {action_penalty: 8, threads: 1}
