description: "standard (400k env steps), IRL seed 0, second Ant bag (scripts/record_bag ant --seed 2000), feature induction every 5 iterations from iteration 10 (gap: trajectory), sac.action_penalty 8"
base: standard
induction: {every: 5, start: 10, gap: trajectory}
sac: {action_penalty: 8.0, threads: 1}
