# the standard profile (400k env steps) with the SAC update on one thread, so that two runs share the two cores
description: 400k env steps per IRL run, one SAC thread
irl:
  iterations: 75
  sac_steps_first: 30000
  sac_steps_per_iteration: 5000
sac:
  buffer_capacity: 400000
  threads: 1
