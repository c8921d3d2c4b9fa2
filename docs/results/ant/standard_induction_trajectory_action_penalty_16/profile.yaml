description: "standard (400k env steps), IRL seed 0, feature induction every 5 iterations from iteration 10 (gap: trajectory), sac.action_penalty 16"
base: standard
induction: {every: 5, start: 10, gap: trajectory}
sac: {action_penalty: 16.0, threads: 1}
