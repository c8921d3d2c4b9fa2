description: "the Walker2d second-bag run's profile (docs/results/walker2d/second_bag_standard), IRL seed 1, with feature induction every 5 iterations from iteration 10, gap: trajectory"
base: ../second_bag_standard/profile.yaml
irl: {seed: 1}
induction: {every: 5, start: 10, gap: trajectory}
