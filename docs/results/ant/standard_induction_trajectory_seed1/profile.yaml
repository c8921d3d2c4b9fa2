description: "standard (400k env steps), IRL seed 1, feature induction every 5 iterations from iteration 10, gap over the demos' feature expectations (gap: trajectory)"
base: standard
irl: {seed: 1}
induction: {every: 5, start: 10, gap: trajectory}
