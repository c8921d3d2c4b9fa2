# the standard profile with one SAC thread, and feature induction on for every task while the
# verdict says the learner does not do what the demos do: the Della Pietra gain (learner-std gap)
# over the selection's candidates, simplest terms, near-copies skipped, |gap| >= 1, every 5 from 10
description: 400k env steps per IRL run, one SAC thread, gain induction with simplest terms while the verdict fails
irl:
  iterations: 75
  sac_steps_first: 30000
  sac_steps_per_iteration: 5000
sac:
  buffer_capacity: 400000
  threads: 1
induction:
  every: 5
  start: 10
  gap: gain
  max_correlation: 0.95
  min_gap: 1
  only_while_failing: true
tasks:
  ant:
    induction: {gap: gain, max_correlation: 0.95, min_gap: 1, only_while_failing: true}
