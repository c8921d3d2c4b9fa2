# IRL profile "standard": 30k + 74 x 5k = 400k env steps per run (0.8 % of the paper's 5e7),
# the budget of docs/RESULTS.md. Its values are the defaults; they are listed so that the
# budget reads here. See quick.yaml for what a profile holds.
description: 400k env steps per IRL run
irl:
  iterations: 75                 # IRL iterations (>= 1), one reward step each
  sac_steps_first: 30000         # env steps of the first iteration, on the initial reward (>= 1)
  sac_steps_per_iteration: 5000  # new env steps of each later iteration (>= 1)
sac:
  buffer_capacity: 400000        # replay transitions kept (>= 1): every transition of the run
# Pinned on 2026-12-24 (ant block): config/tasks/ant.yaml, which a profile's top-level keys do not
# override, has since changed; this block keeps the settings the runs here used (settings.yaml).
tasks:
  ant: {irl: {expert_reset_prob: 0.5}, sac: {action_penalty: 0, updates_per_transition: 0.5}}
