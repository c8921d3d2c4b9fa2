description: "long (1e6 env steps), IRL seed 1, Ant's shipped task file (induction every 5 from 10, trajectory gap; sac.action_penalty 8; one update per env step, no expert resets)"
# Run as the extension of docs/results/ant/standard_induction_trajectory_action_penalty_8_seed1 (400k, the same
# settings but irl.iterations 75 and sac.buffer_capacity 400000): a copy of that run directory, then
# treward learn --task ant --mode proposed --bag ant_demo.bag --profile this file --out COPY --resume
base: long
irl: {seed: 1}
sac: {threads: 1}
