# IRL profile "long": standard for 1e6 env steps per run (30k + 194 x 5k), the most the
# results' targets allow (2 % of the paper's 5e7).
description: 1e6 env steps per IRL run
base: standard
irl:
  iterations: 195
sac:
  buffer_capacity: 1000000       # every transition of the run
