# standard for twice as long: 30k + 149 x 5k = 775k env steps (an experiment of docs/RESULTS.md).
description: standard for twice as long - 775k env steps
base: standard
irl:
  iterations: 150
sac:
  buffer_capacity: 800000
