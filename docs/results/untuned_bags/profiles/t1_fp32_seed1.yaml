# the standard profile (400k env steps), one SAC thread, precision fp32, IRL seed 1
description: 400k env steps per IRL run, one SAC thread, fp32, IRL seed 1
irl:
  iterations: 75
  sac_steps_first: 30000
  sac_steps_per_iteration: 5000
  seed: 1
sac:
  buffer_capacity: 400000
  threads: 1
  precision: fp32
