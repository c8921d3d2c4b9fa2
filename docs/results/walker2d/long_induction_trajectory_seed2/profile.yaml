description: "long (1e6 env steps), IRL seed 2, feature induction every 5 iterations from iteration 10 (gap: trajectory)"
# Run as the extension of docs/results/walker2d/standard_induction_trajectory_seed2 (400k, the same settings but
# irl.iterations 75 and sac.buffer_capacity 400000): a copy of that run directory, then
# treward learn --task walker2d --mode proposed --bag walker2d_demo.bag --profile this file --out COPY --resume
base: long
irl: {seed: 2}
induction: {every: 5, start: 10, gap: trajectory}
sac: {threads: 1}
