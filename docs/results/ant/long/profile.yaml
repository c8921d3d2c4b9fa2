# IRL profile "long": standard for 1e6 env steps per run (30k + 194 x 5k), the most the
# results' targets allow (2 % of the paper's 5e7).
description: 1e6 env steps per IRL run
base: standard
irl:
  iterations: 195
sac:
  buffer_capacity: 1000000       # every transition of the run
# Pinned on 2026-12-24 (ant block): config/tasks/ant.yaml, which a profile's top-level keys do not
# override, has since changed; this block keeps the settings the runs here used (settings.yaml).
tasks:
  ant: {irl: {expert_reset_prob: 0.5}, sac: {action_penalty: 0, updates_per_transition: 0.5}}
