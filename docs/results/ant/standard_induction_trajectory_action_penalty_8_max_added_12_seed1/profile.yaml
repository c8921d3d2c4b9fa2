description: "standard (400k env steps), IRL seed 1, feature induction every 5 iterations from iteration 10 (gap: trajectory), at most 12 induced terms (20 + 12 = 32, the cap), sac.action_penalty 8"
base: standard
irl: {seed: 1}
induction: {every: 5, start: 10, gap: trajectory, max_added: 12}
sac: {action_penalty: 8.0, threads: 1}
