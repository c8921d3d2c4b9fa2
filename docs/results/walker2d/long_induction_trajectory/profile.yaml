description: "long (1e6 env steps), IRL seed 0, feature induction every 5 iterations from iteration 10 (gap: trajectory)"
base: long
irl: {seed: 0}
induction: {every: 5, start: 10, gap: trajectory}
sac: {threads: 1}
