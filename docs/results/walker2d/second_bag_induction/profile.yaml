description: "the Walker2d second-bag run's profile (docs/results/walker2d/second_bag_standard), with feature induction every 5 iterations from iteration 10"
base: ../second_bag_standard/profile.yaml
induction: {every: 5, start: 10}
