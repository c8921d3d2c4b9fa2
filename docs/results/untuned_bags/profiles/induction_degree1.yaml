# the standard profile with one SAC thread, and feature induction on for every task: the Della
# Pietra gain (learner-std gap) over the degree-1 terms, every 5 iterations from 10
description: 400k env steps per IRL run, one SAC thread, gain induction of degree-1 terms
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
  max_degree: 1
tasks:
  ant:
    induction: {gap: gain, max_degree: 1}
